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
# --- strict readers (issue "Every input checked"): each corruption below would have changed a result
echo "-- a stray space inside a number shifts the columns: more values than the header"
mkdir -p s; cp "$state.walls.txt" s/x.walls.txt; cp "$state.contacts.dump" s/x.contacts.dump
awk 'NR == 12 { sub(/ /, " 1 ") } { print }' "$state.atoms.dump" > s/x.atoms.dump
"$expect" "x.atoms.dump:12: more than the header's 13 values" "$build/packing-state" --state s/x
echo "-- a number with two points, a count with letters, a time step with letters"
awk 'NR == 12 { $3 = "1.5.5" } { print }' "$state.atoms.dump" > s/x.atoms.dump
"$expect" "x.atoms.dump:12: column 'x': '1.5.5' is not a finite number" "$build/packing-state" --state s/x
awk 'NR == 4 { $0 = $0 "abc" } { print }' "$state.atoms.dump" > s/x.atoms.dump
"$expect" "x.atoms.dump:4: bad atom count" "$build/packing-state" --state s/x
awk 'NR == 2 { $0 = "2x00" } { print }' "$state.atoms.dump" > s/x.atoms.dump
"$expect" "x.atoms.dump:2: bad time step '2x00'" "$build/packing-state" --state s/x
echo "-- a NUL byte inside a number"
sed '12s/\./.\x00/' "$state.atoms.dump" > s/x.atoms.dump
grep -qaP '\x00' s/x.atoms.dump || { echo "the test made no NUL byte"; exit 1; }
"$expect" "x.atoms.dump:12: column 'x': '0.?.*' is not a finite number" "$build/packing-state" --state s/x
echo "-- a last line cut inside its number (no newline)"
head -c -3 "$state.atoms.dump" > s/x.atoms.dump
"$expect" "x.atoms.dump: the last line has no newline: the file was cut" "$build/packing-state" --state s/x
head -c -2 "$state.walls.txt" > s/x.walls.txt; cp "$state.atoms.dump" s/x.atoms.dump
"$expect" "x.walls.txt: the last line has no newline" "$build/packing-state" --state s/x
cp "$state.walls.txt" s/x.walls.txt
echo "-- columns in another order (z x y ...) read by name: the same state"
awk 'BEGIN { OFS = " " } /^ITEM: ATOMS/ { n = split($0, h, " "); for (i = 3; i <= n; i++) c[h[i]] = i - 2 }
     /^ITEM: ATOMS/ { print "ITEM: ATOMS z x y id type vx vy vz radius mass v_wall_fx v_wall_fy v_wall_fz"; atoms = 1; next }
     atoms { print $c["z"], $c["x"], $c["y"], $c["id"], $c["type"], $c["vx"], $c["vy"], $c["vz"], $c["radius"], $c["mass"], $c["v_wall_fx"], $c["v_wall_fy"], $c["v_wall_fz"]; next }
     { print }' "$state.atoms.dump" > s/x.atoms.dump
"$build/packing-state" --state s/x --summary s/x.summary.csv --forces s/x.forces.csv > /dev/null
"$build/packing-state" --state "$state" --summary s/ref.summary.csv --forces s/ref.forces.csv > /dev/null
"$(dirname "$expect")/compare_summaries.sh" s/ref.summary.csv s/x.summary.csv 0
echo "-- a contact with coincident centres"
awk 'NR == 10 { $4 = $1; $5 = $2; $6 = $3 } { print }' "$state.contacts.dump" > s/x.contacts.dump
"$expect" "x.contacts.dump: contact .* has coincident centres" "$build/packing-state" --state s/x
