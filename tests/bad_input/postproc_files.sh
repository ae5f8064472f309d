#!/usr/bin/env bash
# postproc_files.sh BUILD WORK FCC_STATE: a missing, truncated or malformed state file, or a malformed
# table, is refused with a message naming the file and a non-zero exit (no crash).
set -euo pipefail
build=$1; work=$2; state=$3
expect=$(cd "$(dirname "$0")/.." && pwd)/expect_error.sh
rm -rf "$work"; mkdir -p "$work"; cd "$work"
echo "-- missing state"
"$expect" "packing-state: .*cannot open file" "$build/packing-state" --state none
echo "-- truncated atoms dump"
cp "$state.walls.txt" t.walls.txt; cp "$state.contacts.dump" t.contacts.dump; head -c 20000 "$state.atoms.dump" > t.atoms.dump
"$expect" "truncated|was cut|fewer than" "$build/packing-state" --state t
echo "-- malformed contacts dump"
cp "$state.walls.txt" m.walls.txt; cp "$state.atoms.dump" m.atoms.dump; sed '12s/^[^ ]*/abc/' "$state.contacts.dump" > m.contacts.dump
"$expect" "is not a finite number" "$build/packing-state" --state m
echo "-- malformed law table"
printf '1e-9 2e-9\n3e-9 x\n' > bad.txt
"$expect" "bad.txt:2: .x. is not a finite number" "$build/rough-law" check-normal --S_q 1e-6 --file bad.txt
