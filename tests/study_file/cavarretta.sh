#!/usr/bin/env bash
# cavarretta.sh BUILD WORK: law.model = "rough/cavarretta" runs from a study file (studies/cavarretta.toml,
# the scene of studies/main-job.toml) end to end, and
#  - every FCC wave agrees with the layer chain of the Cavarretta law (same lattice, pulse and step; 0.5 %,
#    the lattice tests' tolerance; P-P within 3 % of dL/dt, dL/dt within 2 % of the long-wave value);
#  - going from the paper's law to Cavarretta's moves V_S as the chains of the two laws predict (0.2 %:
#    one step and pulse, so the picking errors largely cancel). With the same delta_2 the two laws share
#    their transitional and hertzian stages up to the shift delta_1 (Eqs. 6, 9, 11 with delta_T2 - delta_1
#    unchanged), so they differ only where the paper's law is in its asperity stage: at S_q = 1 um and
#    0.1 MPa (N about 0.5 N < N_T1 = 1.9 N) the chains differ by 29 %, and the test asks for at least 5 %
#    there, so the model really changed; at 1 MPa (transitional) by 0.06 %;
#  - a smooth contact of the Cavarretta law is Hertz offset by delta_2: the same V_S as the paper's smooth
#    law within 0.2 % (the offset changes the overlaps, not the stiffness at a force).
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
status=0
for law in main-job cavarretta; do
  study=$root/studies/$law.toml
  bash "$root/scripts/study.sh" "$study" --out "$work/$law" --dt 2e-8 > "$work/$law.txt" || { tail -20 "$work/$law.txt"; exit 1; }
  grep -Eq "^variable normal_model +index $( [ $law = cavarretta ] && echo 'rough/cavarretta' || echo rough) " \
    "$work/$law/waves/fcc_Sq1e-6_sigma1e5.plan.liggghts" || { echo "$law: the wave's include does not name the law's model"; status=1; }
  for S_q in 0 1e-6; do
    for sigma in 1e5 1e6; do
      "$build/lattice-chain" --study "$work/$law/study.toml" --S_q $S_q --sigma $sigma --dt 2e-8 --out "$work/$law.chain_Sq${S_q}_sigma$sigma" > /dev/null
      "$build/wave-velocity" --run "$work/$law.chain_Sq${S_q}_sigma$sigma" --no-plot > /dev/null
    done
  done
done
grep -Eq "^model = .rough/cavarretta.$" "$work/cavarretta/states/fcc/fcc_Sq1e-6_sigma1e5.manifest.toml" ||
  { echo "the state's manifest does not record the Cavarretta law"; status=1; }
for S_q in 0 1e-6; do
  for sigma in 1e5 1e6; do
    name=fcc_Sq${S_q}_sigma$sigma
    echo "-- Cavarretta law, S_q = $S_q m, sigma' = $sigma Pa: DEM against its layer chain"
    "$build/velocity-compare" --run "$work/cavarretta/waves/$name" --reference "$work/cavarretta.chain_Sq${S_q}_sigma$sigma" \
      --tolerance 0.005 --self 0.03 --long-wave 0.02 || status=1
    min_change=0; [ $S_q = 1e-6 ] && [ $sigma = 1e5 ] && min_change=0.05
    echo "-- paper's law -> Cavarretta law, S_q = $S_q m, sigma' = $sigma Pa: DEM change against the chains' change"
    "$build/velocity-compare" --run "$work/main-job/waves/$name" --reference "$work/main-job.chain_Sq${S_q}_sigma$sigma" \
      --scaled-run "$work/cavarretta/waves/$name" --scaled-reference "$work/cavarretta.chain_Sq${S_q}_sigma$sigma" \
      --scaled-tolerance 0.002 --scaled-min-change $min_change || status=1
  done
  if [ $S_q = 0 ]; then
    echo "-- smooth: Cavarretta's Hertz offset by delta_2 has the paper's smooth V_S (0.2 %)"
    "$build/velocity-compare" --run "$work/cavarretta/waves/fcc_Sq0_sigma1e5" --reference "$work/main-job/waves/fcc_Sq0_sigma1e5" \
      --tolerance 0.002 || status=1
  fi
done
"$build/results-compare" --a "$work/main-job" --a-label paper --b "$work/cavarretta" --b-label Cavarretta --out "$work/comparison" || status=1
exit $status
