#!/usr/bin/env bash
# The main job (README quick start): installs what is missing, builds, and runs studies/main-job.toml:
# a reduced FCC lattice (4 x 4 x 40 layers) with S_q = 0 and 1 um at sigma' = 0.1 and 1 MPa, an S-wave
# through each (the paper's pulse), and V_S by P-P and dL/dt printed against the analytic references: the
# layer chain (same lattice, material and pulse, dispersion included; hold 0.5 %) and the long-wave
# lattice value. About a minute on 2 cores; the report is build/main-job/report.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/lib.sh"
bash "$root/scripts/build.sh"
study=$root/studies/main-job.toml
work=$root/build/main-job
LIGGGHTS_ROUGH_BUILD=$BUILD bash "$root/scripts/study.sh" "$study" --out "$work" --np "${NP:-1}"
echo
echo "== V_S of the reduced FCC lattice ($("$BUILD/study-plan" get "$study" samples.fcc_layers) spheres x spheres x layers) against the analytic references"
printf "%-8s %-9s | %-22s | %-22s | %s\n" "S_q [m]" "sigma'" "V_S,P-P  (chain)  [m/s]" "V_S,dL/dt (chain) [m/s]" "long-wave [m/s]"
status=0
while IFS= read -r -u 3 job; do
  eval "$job"   # packing, S_q, sigma, state, wave
  chain=$work/chain_Sq${S_q}_sigma$sigma
  # the layer chain of the same lattice, material and pulse, at a step well inside its stability limit
  "$BUILD/lattice-chain" --study "$study" --S_q "$S_q" --sigma "$sigma" --dt 2e-8 --out "$chain" > /dev/null
  "$BUILD/wave-velocity" --run "$chain" --no-plot > /dev/null
  "$BUILD/velocity-compare" --run "$wave" --reference "$chain" --tolerance 0.005 --row "$(printf "%-8s %-9s" "$S_q" "$sigma")" || status=1
done 3< <("$BUILD/study-plan" jobs "$study" --out "$work" --kind wave)
echo "report: $work/report.md; ParaView: $work/waves/*.pvd"
exit $status
