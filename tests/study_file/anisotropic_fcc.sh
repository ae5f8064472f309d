#!/usr/bin/env bash
# anisotropic_fcc.sh BUILD WORK: stress.ratios and wave.kind = ["S", "S_y", "P"] on the FCC lattice
# (docs/anisotropic_stress.md), 4 x 4 x 40, S_q = 1 um, p' = 0.1 MPa, ratios [0.8, 1.25]:
#  - LIGGGHTS' own contact and wall forces carry each principal stress of the construction (1e-5; measured
#    1e-6 and better: the lattice is built at its overlaps);
#  - each of the three waves equals the layer chain of the same anisotropic lattice, polarisation and
#    pulse within 0.5 % (measured 0.03-0.09 %), and the change from x to y polarisation (6.5 %: the rows
#    along the polarisation resist the spheres' rotation) equals the chain's within 0.2 %; at least 3 %
#    of change is required, so that a y-wave that ran as an x-wave fails;
#  - the manifest records the ratios, and an isotropic state is refused for the anisotropic study.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
status=0
bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out "$work/study" --S_q 1e-6 --sigma 1e5 --dt 2e-8 --vtk-dt 0 \
  --set 'stress.ratios=[0.8, 1.25]' --set 'wave.kind=["S", "S_y", "P"]' > "$work/study.txt" || { tail -20 "$work/study.txt"; exit 1; }
name=fcc_Sq1e-6_sigma1e5
state=$work/study/states/fcc/$name wave=$work/study/waves/$name
echo "-- each principal stress from LIGGGHTS' forces"
"$build/packing-state" --state "$state" --sigma 1e5 --ratios 0.8 1.25 --tolerance 1e-5 --summary "$work/check.csv" || status=1
grep -Eq '^ratios = \[ 0\.8[0-9]*, 1\.25 \]$' "$state.manifest.toml" || { echo "the state manifest does not record the ratios"; status=1; }
for direction in x y z; do
  run=$wave; [ $direction = y ] && run=${wave}_S_y; [ $direction = z ] && run=${wave}_P
  echo "-- $direction: DEM against the layer chain"
  bash "$root/tests/wave/fcc_vs_chain.sh" "$build" "$run" "$work/chain_$direction" \
    --study "$work/study/study.toml" --S_q 1e-6 --sigma 1e5 --direction $direction || status=1
done
echo "-- x -> y polarisation: the change against the chain's"
"$build/velocity-compare" --run "$wave" --reference "$work/chain_x" --scaled-run "${wave}_S_y" --scaled-reference "$work/chain_y" \
  --scaled-tolerance 0.002 --scaled-min-change 0.03 --tolerance 0.005 || status=1
echo "-- an isotropic state is refused for the anisotropic study"
bash "$root/scripts/prepare-fcc.sh" --study "$root/studies/main-job.toml" --out "$work/isotropic" --S_q 1e-6 --sigma 1e5 > "$work/isotropic.txt" ||
  { tail "$work/isotropic.txt"; exit 1; }
if bash "$root/scripts/prepare-fcc.sh" --study "$work/study/study.toml" --out "$work/isotropic" --S_q 1e-6 --sigma 1e5 > "$work/refused.txt" 2>&1; then
  echo "prepare-fcc.sh kept an isotropic state for the anisotropic study"; status=1
elif ! grep -q "stress.ratios" "$work/refused.txt"; then
  echo "the refusal does not name stress.ratios:"; tail -5 "$work/refused.txt"; status=1
fi
exit $status
