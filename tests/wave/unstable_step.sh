#!/usr/bin/env bash
# unstable_step.sh BUILD STATE DIR: a time step above the critical one (1.5e-6 s for the 40-layer state
# at 0.1 MPa, critical-timestep) is caught by the deck's stability guard: the run stops with a message
# naming the cause, wave.sh exits with 3, and no velocity is written.
set -uo pipefail
build=$1; state=$2; dir=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$dir"; mkdir -p "$dir"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/wave.sh" --state "$state" --dt 2e-6 --vtk-dt 0 --out "$dir/unstable" > "$dir/out.txt" 2>&1
rc=$?
cat "$dir/out.txt"
[ $rc -eq 3 ] && grep -q 'unstable integration' "$dir/out.txt" && [ ! -f "$dir/unstable.velocity.csv" ]
