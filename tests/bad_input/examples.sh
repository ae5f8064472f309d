#!/usr/bin/env bash
# examples.sh BUILD WORK RUN: the examples of the issue "Every input checked" that are not covered by the
# other bad-input scripts, one expectation each: a VTK snapshot with a negative point count, runs that
# would never end, out-of-range wave options refused before anything runs, and no shell behind a figure.
set -euo pipefail
build=$1; work=$2; run=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd); expect=$here/../expect_error.sh
rm -rf "$work"; mkdir -p "$work"; cd "$work"
state=$(dirname "$run")/fcc_Sq0_sigma1e5
echo "-- a VTK snapshot whose NumberOfPoints is negative"
for f in wave.txt walls.txt line.dump; do cp "$run.$f" "neg.$f"; done
first=$(ls "$run"_*.vtu | head -1)
sed 's/NumberOfPoints="[0-9]*"/NumberOfPoints="-5"/' "$first" > "neg_${first##*_}"
"$expect" "NumberOfPoints '-5' is not a count" "$build/vtk-series" --run neg
echo "-- lattice-chain runs that would not end"
"$expect" "steps \(more than 2e8\)" "$build/lattice-chain" --sigma 1e5 --layers-z 40 --dt 1e-14 --out c
"$expect" "more than 1e7 records" "$build/lattice-chain" --sigma 1e5 --layers-z 40 --t-end 10 --dt 1e-7 --out c
echo "-- wave options out of range, refused before LIGGGHTS runs"
w=(env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state "$state" --out x)
"$expect" "--dt 0 is outside" "${w[@]}" --dt 0
"$expect" "--A 0 is outside" "${w[@]}" --A 0
"$expect" "--vtk-dt -1 is outside" "${w[@]}" --vtk-dt -1
"$expect" "--mu -0.5 is outside" "${w[@]}" --mu -0.5
[ ! -e x.log ] || { echo "LIGGGHTS ran for a refused option"; exit 1; }
echo "-- a figure's path is never handed to a shell"
cp "$run.wave.txt" p.wave.txt; cp "$run.walls.txt" p.walls.txt; cp "$run.line.dump" p.line.dump
"$build/wave-velocity" --run p --out "y'; touch INJECTED; echo '" > /dev/null || true
[ ! -e INJECTED ] && echo "no file INJECTED: the path was not run as a command"
