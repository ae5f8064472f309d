#!/usr/bin/env bash
# The main job (README quick start): installs what is missing, builds, and runs a small version of the
# study: a reduced FCC lattice (4 x 4 x 40 layers) with S_q = 0 and 1 um at sigma' = 0.1 and 1 MPa, an
# S-wave through each (the paper's pulse), and V_S by P-P and dL/dt printed against the analytic
# references: the layer chain (same lattice and pulse, dispersion included; hold 0.5 %) and the
# long-wave lattice value. A few minutes on 2 cores; the report is build/main-job/report.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/lib.sh"
bash "$root/scripts/build.sh"
bin=$root/build
work=$root/build/main-job
layers=40; roughness="0 1e-6"; stresses="1e5 1e6"; dt=auto
LIGGGHTS_ROUGH_BUILD=$bin bash "$root/scripts/study.sh" --out "$work" --packings fcc --S_q "$roughness" \
  --sigma "$stresses" --layers-z "$layers" --dt "$dt" --vtk-dt 2e-5 --np "${NP:-1}"
echo
echo "== V_S of the reduced FCC lattice ($layers layers) against the analytic references"
printf "%-8s %-9s | %-22s | %-22s | %s\n" "S_q [m]" "sigma'" "V_S,P-P  (chain)  [m/s]" "V_S,dL/dt (chain) [m/s]" "long-wave [m/s]"
status=0
for S_q in $roughness; do
  for sigma in $stresses; do
    run=$work/waves/fcc_Sq${S_q}_sigma$sigma; chain=$work/chain_Sq${S_q}_sigma$sigma
    long=$("$bin/lattice-chain" --S_q "$S_q" --sigma "$sigma" --layers-z $layers --dt 2e-8 --out "$chain" | awk '/long-wave/ { print $12 }')
    "$bin/wave-velocity" --run "$chain" --no-plot > /dev/null
    line=$(awk -v a="$(velocity_of "$run" p-p)" -v b="$(velocity_of "$chain" p-p)" -v c="$(velocity_of "$run" dl-dt)" -v d="$(velocity_of "$chain" dl-dt)" -v l="$long" \
      'BEGIN { e1 = 100 * (a / b - 1); e2 = 100 * (c / d - 1); ok = (e1 < 0.5 && e1 > -0.5 && e2 < 0.5 && e2 > -0.5)
               printf "%8.2f (%8.2f) %+6.3f%% | %8.2f (%8.2f) %+6.3f%% | %8.2f  %s", a, b, e1, c, d, e2, l, ok ? "ok" : "OFF"; exit !ok }') || status=1
    printf "%-8s %-9s | %s\n" "$S_q" "$sigma" "$line"
  done
done
echo "report: $work/report.md; ParaView: $work/waves/*.pvd"
exit $status
