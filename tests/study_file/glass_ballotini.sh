#!/usr/bin/env bash
# glass_ballotini.sh BUILD WORK: studies/glass-ballotini.toml, a second material, runs end to end
# (reduced: S_q 0 and 0.4 um, the FCC lattice of the file and 500-sphere RDP paths) and its FCC V_S agree
# with the layer chain of that material (same lattice and pulse; 0.5 %, the lattice tests' tolerance)
# and with its long-wave value (dL/dt within 2 %: the 40-layer lattice disperses the 50 kHz pulse by
# about 1 %); P-P within 3 % of dL/dt (the paper's agreement); on the random packing the analytical
# model (homogeneous contacts) is stiffer than the DEM, as in the paper.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"
bash "$root/scripts/study.sh" "$root/studies/glass-ballotini.toml" --out "$work" --S_q "0 0.4e-6" --n 500 > "$work.txt" ||
  { tail -20 "$work.txt"; exit 1; }
study=$work/study.toml
status=0; fcc_waves=0
while IFS= read -r -u 3 job; do
  eval "$job"   # packing, S_q, sigma, state, wave
  [ "$packing" = fcc ] || continue
  chain=$work/chain_Sq${S_q}_sigma$sigma
  "$build/lattice-chain" --study "$study" --S_q "$S_q" --sigma "$sigma" --dt 2e-8 --out "$chain" > /dev/null
  "$build/wave-velocity" --run "$chain" --no-plot > /dev/null
  echo "-- fcc S_q = $S_q m, sigma' = $sigma Pa"
  "$build/velocity-compare" --run "$wave" --reference "$chain" --tolerance 0.005 --self 0.03 --long-wave 0.02 || status=1
  fcc_waves=$((fcc_waves + 1))
done 3< <("$build/study-plan" jobs "$study" --out "$work" --kind wave)
[ "$fcc_waves" -eq 4 ] || { echo "expected 4 FCC waves, got $fcc_waves"; status=1; }
echo "-- rdp: analytical G0 above the DEM G0 (paper), every row with V_S"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["packing"] == "rdp" { n++; r = $c["G0_analytic_MPa"] / $c["G0_MPa"]; printf "rdp S_q %s sigma %s: V_pp %s m/s, analytic / DEM G0 = %.3f\n", $c["S_q"], $c["sigma"], $c["V_pp"], r; if (!(r > 1)) bad = 1 }
  END { exit (bad || n != 4) }' "$work/g0.csv" || status=1
exit $status
