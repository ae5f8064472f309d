#!/usr/bin/env bash
# bad_wave_input.sh BUILD WORK RUN: malformed, truncated or missing input to the wave postprocessors and
# bad options of the wave script give a message naming the problem and a non-zero exit (no crash).
set -uo pipefail
build=$1; work=$2; good=$3; root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
fails=0
# expect REGEX COMMAND...: a non-zero exit (not a crash) with REGEX (extended) in the message (expect_error.sh)
expect() { "$root/tests/expect_error.sh" "$@" | sed 's/^/  /' || { echo "  FAIL: $*"; fails=$((fails + 1)); }; }
copy() { for s in wave.txt walls.txt line.dump; do cp "$good.$s" "$work/$1.$s"; done; }
expect "cannot open" "$build/wave-velocity" --run "$work/missing"
copy truncated; head -c 20000 "$good.walls.txt" > "$work/truncated.walls.txt"
expect "truncated|columns" "$build/wave-velocity" --run "$work/truncated"
copy garbage; sed -i '50s/.*/1e-5 abc 0 0 0 0 0 0/' "$work/garbage.walls.txt"
expect "not a finite number" "$build/wave-spectrum" --run "$work/garbage"
copy nokey; grep -v '^area' "$good.wave.txt" > "$work/nokey.wave.txt"
expect "no value for 'area'" "$build/wave-velocity" --run "$work/nokey"
copy cutline; head -n 200 "$good.line.dump" > "$work/cutline.line.dump"
expect "truncated|was cut|fewer than|frames" "$build/wave-velocity" --run "$work/cutline"
expect "arguments were not expected" "$build/wave-velocity" --run "$good" --bogus 1
expect "truncated|columns" "$build/wave-signal-difference" --reference "$good" --run "$work/truncated"
expect "--run is required" "$build/wave-signal-difference" --reference "$good"
expect "unknown packing" "$build/g0-table" --results <(printf 'packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz\nhex,0,1e5,0,0.5,6,300,,,\n')
expect "truncated" "$build/g0-table" --results <(printf 'packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz\nfcc,0,1e5\n')
expect "no saved state" bash "$root/scripts/wave.sh" --state "$work/none" --packing fcc --S_q 0 --sigma 1e5 --out "$work/x"
state=$(dirname "$good")/fcc_Sq0_sigma1e5
expect "S_q 1e-6 differs from the state.s 0" bash "$root/scripts/wave.sh" --state "$state" --packing fcc --S_q 1e-6 --sigma 1e5 --out "$work/x"
expect "packing: hex not in" "$build/wave-plan" --state "$good" --packing hex --sigma 1e5
expect "pulse: square not in" "$build/lattice-chain" --sigma 1e5 --layers-z 10 --pulse square --out "$work/c"
expect "direction: w not in" "$build/lattice-chain" --sigma 1e5 --layers-z 10 --direction w --out "$work/c"
expect "sigma: Value 0 not in range" "$build/lattice-chain" --sigma 0 --layers-z 10 --out "$work/c"
exit $fails
