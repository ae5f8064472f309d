#!/usr/bin/env bash
# series_velocity.sh BUILD WORK STOCK_LIGGGHTS: V,dL/dt from VTK series (wave-velocity --series,
# docs/series_velocity.md).
# 1. Our own run: an S-wave through a 40-layer FCC state at 0.1 MPa with snapshots every 2e-6 s; V from
#    the .pvd against V from the line's every-step text dump. The snapshot interval bounds the difference
#    (no pick is off by more than half an interval: V within interval / T_span, printed as relative_bound,
#    1.9 % here); measured: 0.1 % or less.
# 2. A run this project did not make: stock LIGGGHTS, stock hertz/history, a P-wave up a simple cubic
#    column of 1,600 spheres (tests/view/stock_sc_column.liggghts), a plain NAME_*.vtu series with
#    compute displace/atom. Reference: the 1-D chain's long-wave V = a sqrt(k/m), k = 2 E* sqrt(R/2)
#    delta0^(1/2) (docs/series_velocity.md). Tolerance 1.5 %: the snapshot bound (0.82 %) plus the
#    chain's dispersion at the pulse's frequencies (group velocity cos(asin(f/f_c)): 0.2 % at 5 kHz,
#    0.7 % at 10 kHz, f_c = 84 kHz). Measured: -0.04 %.
# 3. Refused by name: positions below their Float32 resolution, a missing array, a cut snapshot,
#    unevenly spaced snapshots, a pattern without a step.
set -euo pipefail
build=$1; work=$2; stock=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
expect=$root/tests/expect_error.sh
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"; cd "$work"
checks=0; ok() { checks=$((checks + 1)); echo "ok: $*"; }
column() {  # column FILE NAME: the value of NAME in the first data row
  awk -F, -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i } NR == 2 && k { print $k }' "$1"
}

echo "== 1. our run: series against the line"
bash "$root/scripts/prepare-fcc.sh" --out states --S_q 0 --sigma 1e5 --layers-z 40 > /dev/null
bash "$root/scripts/wave.sh" --state states/fcc_Sq0_sigma1e5 --out s --vtk-dt 2e-6 > /dev/null
"$build/wave-velocity" --series s.pvd --out series
line=$(awk -F, '$1 == "dl-dt" && $5 == "ok" { print $2 }' s.velocity.csv)
V=$(column series.series_velocity.csv V_m_per_s); bound=$(column series.series_velocity.csv relative_bound)
awk -v v="$V" -v l="$line" -v b="$bound" 'BEGIN { d = v / l - 1; printf "series %.3f m/s, line %.3f m/s: %.3f %% (bound %.2f %%)\n", v, l, 100 * d, 100 * b; exit !(d <= b && d >= -b && b < 0.03) }' &&
  ok "our run's series gives the line's V within the snapshot bound"

echo "== 2. stock LIGGGHTS, a deck of its own"
paper=$root/studies/paper.toml; get() { "$build/study-plan" get "$paper" "$1"; }
G=$(get material.shear_modulus); nu=$(get material.poisson_ratio); rho=$(get material.density); D=$(get particles.diameter)
mkdir stock && (cd stock && "$stock" -in "$root/tests/view/stock_sc_column.liggghts" -log log.txt \
  -var G "$G" -var nu "$nu" -var rho "$rho" -var D "$D" > screen.txt)
"$build/wave-velocity" --series 'stock/stock_*.vtu' --step-time 3e-7 --f 5000 --direction z --displacement 'c_d[1-3]' --out stock/v
V=$(column stock/v.series_velocity.csv V_m_per_s)
awk -v v="$V" -v D="$D" -v G="$G" -v nu="$nu" -v rho="$rho" 'BEGIN { R = D / 2; E = 2 * G * (1 + nu); Es = E / (2 * (1 - nu^2)); N = 0.645
  d0 = (3 * N / (4 * Es * sqrt(R / 2)))^(2/3); k = 2 * Es * sqrt(R / 2) * sqrt(d0); m = rho * atan2(0, -1) * D^3 / 6
  ref = (D - d0) * sqrt(k / m); d = v / ref - 1
  printf "stock series V_P %.3f m/s, chain a sqrt(k/m) %.3f m/s: %.3f %% (tolerance 1.5 %%)\n", v, ref, 100 * d; exit !(d < 0.015 && d > -0.015) }' &&
  ok "a stock LIGGGHTS series gives the chain's V"

echo "== 3. refused"
"$expect" "stock_0.vtu: the spheres move by at most .* within 100 times the resolution of the stored positions" \
  "$build/wave-velocity" --series 'stock/stock_*.vtu' --step-time 3e-7 --f 5000 --direction z --displacement positions --out x
"$expect" "no point array 'c_vel' \(it has: id, radius, c_d\[1-3\]\)" \
  "$build/wave-velocity" --series 'stock/stock_*.vtu' --step-time 3e-7 --f 5000 --direction z --displacement c_vel --out x
mkdir cut && cp stock/stock_*.vtu cut/ && last=$(ls cut/stock_*.vtu | sort -t_ -k2 -n | tail -1) && head -c 2000 "$last" > "$last.part" && mv "$last.part" "$last"
"$expect" "$(basename "$last"): unreadable or empty VTK snapshot|$(basename "$last"): no NumberOfPoints" \
  "$build/wave-velocity" --series 'cut/stock_*.vtu' --step-time 3e-7 --f 5000 --direction z --displacement 'c_d[1-3]' --out x
mkdir gap && cp stock/stock_*.vtu gap/ && rm gap/stock_99.vtu
"$expect" "snapshots are not evenly spaced in time" \
  "$build/wave-velocity" --series 'gap/stock_*.vtu' --step-time 3e-7 --f 5000 --direction z --displacement 'c_d[1-3]' --out x
"$expect" "a pattern with one '\*' for the step" "$build/wave-velocity" --series stock/stock_0.vtu --f 5000 --out x
"$expect" "a file pattern needs --step-time" "$build/wave-velocity" --series 'stock/stock_*.vtu' --f 5000 --out x
ok "bad series refused by name"
echo "$checks checks passed"
[ "$checks" -eq 3 ]
