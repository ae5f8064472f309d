#!/usr/bin/env bash
# doubled_modulus.sh BUILD WORK: doubling material.shear_modulus in a study file moves V_S of the FCC
# lattice as the layer chain of the two materials predicts (0.2 %: both runs use one step and pulse, so
# their picking errors largely cancel), smooth and rough; the chain's change must be at least 10 %
# (Hertz: V_S ~ E*^(1/3), x 1.26), so the test cannot pass by nothing changing.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
base=$root/studies/main-job.toml doubled=$work/doubled.toml
sed -E 's/^shear_modulus = .*/shear_modulus = 50e9            # Pa: twice main-job.toml'"'"'s/' "$base" > "$doubled"
! cmp -s "$base" "$doubled" || { echo "the edit changed nothing"; exit 1; }
status=0
for name in base doubled; do
  study=$base; [ $name = doubled ] && study=$doubled
  bash "$root/scripts/study.sh" "$study" --out "$work/$name" --sigma 1e5 --dt 2e-8 --vtk-dt 0 > "$work/$name.txt" || { tail "$work/$name.txt"; exit 1; }
  for S_q in 0 1e-6; do
    "$build/lattice-chain" --study "$study" --S_q $S_q --sigma 1e5 --dt 2e-8 --out "$work/$name.chain_Sq$S_q" > /dev/null
    "$build/wave-velocity" --run "$work/$name.chain_Sq$S_q" --no-plot > /dev/null
  done
done
for S_q in 0 1e-6; do
  echo "-- S_q = $S_q m, sigma' = 1e5 Pa: G_p 25 -> 50 GPa"
  "$build/velocity-compare" --run "$work/base/waves/fcc_Sq${S_q}_sigma1e5" --reference "$work/base.chain_Sq$S_q" \
    --scaled-run "$work/doubled/waves/fcc_Sq${S_q}_sigma1e5" --scaled-reference "$work/doubled.chain_Sq$S_q" \
    --scaled-tolerance 0.002 --scaled-min-change 0.1 || status=1
done
exit $status
