#!/usr/bin/env bash
# run_pwave.sh BUILD DIR: a 40-layer FCC state at 0.1 MPa (S_q = 0) and a P-wave through it with VTK
# snapshots (the fixture of the P-wave, MPI, stability and energy tests).
set -euo pipefail
build=$1; dir=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$dir"
bash "$root/scripts/prepare-fcc.sh" --out "$dir" --S_q 0 --sigma 1e5 --layers-z 40 > /dev/null
bash "$root/scripts/wave.sh" --state "$dir/fcc_Sq0_sigma1e5" --direction z --dt 2e-8 --vtk-dt 2e-5 --out "$dir/p"
