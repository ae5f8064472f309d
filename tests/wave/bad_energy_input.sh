#!/usr/bin/env bash
# bad_energy_input.sh BUILD WORK STATE RUN: an energy record that is missing, truncated or of another
# material, and bad --energy-dt values, give a message naming the problem and a non-zero exit (no crash,
# no balance of the wrong law). RUN is a wave run without an energy record.
set -uo pipefail
build=$1; work=$2; state=$3; plain=$4; root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
fails=0
# expect REGEX COMMAND...: a non-zero exit (not a crash) with REGEX (extended) in the message (expect_error.sh)
expect() { "$root/tests/expect_error.sh" "$@" | sed 's/^/  /' || { echo "  FAIL: $*"; fails=$((fails + 1)); }; }
good=$work/good
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/wave.sh" --state "$state" --packing fcc --S_q 0 --sigma 1e5 --vtk-dt 0 --energy-dt 4e-5 --out "$good" > "$work/good.txt" 2>&1 ||
  { cat "$work/good.txt"; echo "FAIL: the energy run itself"; exit 1; }
"$build/wave-energy" --run "$good" > /dev/null || { echo "FAIL: wave-energy on a good record"; fails=$((fails + 1)); }
copy() { for s in wave.txt walls.txt energy_atoms.dump energy_pairs.dump energy_walls.dump; do cp "$good.$s" "$work/$1.$s"; done; }
expect "no energy record" "$build/wave-energy" --run "$plain" --csv "$work/plain.csv"
copy cut; head -c 300000 "$good.energy_pairs.dump" > "$work/cut.energy_pairs.dump"
expect "truncated|was cut|fewer than" "$build/wave-energy" --run "$work/cut"
copy rough; sed -i 's/^S_q .*/S_q 1e-6/' "$work/rough.wave.txt"
expect "differs from the rough law" "$build/wave-energy" --run "$work/rough"
copy nomodulus; grep -v '^G_p' "$good.wave.txt" > "$work/nomodulus.wave.txt"
expect "no value for 'G_p'" "$build/wave-energy" --run "$work/nomodulus"
copy noatoms; rm "$work/noatoms.energy_atoms.dump"
expect "cannot open" "$build/wave-energy" --run "$work/noatoms"
expect "--run is required" "$build/wave-energy"
expect "energy-dt -1 is outside \\[0, 1\\]" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state "$state" --packing fcc --S_q 0 --sigma 1e5 --energy-dt -1 --out "$work/x"
expect "not a finite number" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state "$state" --packing fcc --S_q 0 --sigma 1e5 --energy-dt abc --out "$work/x"
rm -f "$work"/*.energy_*.dump
exit $fails
