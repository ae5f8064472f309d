#!/usr/bin/env bash
# mpi_equals_serial.sh BUILD STATE DIR: an S-wave with 2 MPI ranks (LIGGGHTS' domain decomposition) gives
# the serial V_S (held at 0.01 %; measured: equal to 7 digits on the 40-layer lattice).
set -euo pipefail
build=$1; state=$2; dir=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$dir"; mkdir -p "$dir"
for np in 1 2; do
  bash "$root/scripts/wave.sh" --state "$state" --dt 2e-8 --vtk-dt 0 --np $np --out "$dir/s_np$np" > /dev/null
done
"$build/velocity-compare" --run "$dir/s_np2" --reference "$dir/s_np1" --tolerance 1e-4
