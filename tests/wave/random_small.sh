#!/usr/bin/env bash
# random_small.sh BUILD STATE RUN PACKING: the paper's S-wave through a 500-sphere random state at
# 0.1 MPa (dt 2e-8 s, no snapshots) and its V_S against the stored reference.
set -euo pipefail
build=$1; state=$2; run=$3; packing=$4
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$(dirname "$run")"; mkdir -p "$(dirname "$run")"
bash "$root/scripts/wave.sh" --state "$state" --dt 2e-8 --vtk-dt 0 --out "$run"
"$here/check_random_reference.sh" "$root/tests/reference/random_small_vs.csv" "$packing" "$run" "$state"
