#!/usr/bin/env bash
# wave_records.sh BUILD WORK RUN: a wave record that does not reach the extent its run declares (a run
# killed at half its time), or that holds an impossible value, is refused by every tool that reads it,
# naming the file; a path LIGGGHTS cannot take is refused before a run starts.
set -euo pipefail
build=$1; work=$2; run=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd); expect=$here/../expect_error.sh
rm -rf "$work"; mkdir -p "$work"
for f in wave.txt walls.txt line.dump; do cp "$run.$f" "$work/cut.$f"; cp "$run.$f" "$work/huge.$f"; done
cp "$run"_*.vtu "$work/" 2>/dev/null || true
lines=$(wc -l < "$run.walls.txt")
head -n $((lines / 2)) "$run.walls.txt" > "$work/cut.walls.txt"   # whole lines: only the extent tells
echo "-- wall record cut at half the run"
"$expect" "cut.walls.txt: the record ends at t = .* before the run's end" "$build/wave-velocity" --run "$work/cut" --no-plot
"$expect" "cut.walls.txt: the record ends at t = .* before the run's end" "$build/wave-spectrum" --run "$work/cut" --no-plot
"$expect" "cut.walls.txt: the record ends at t = .* before the run's end" "$build/wave-signal-difference" --reference "$run" --run "$work/cut"
echo "-- line record cut at half the run (whole frames)"
cp "$run.walls.txt" "$work/cut.walls.txt"
awk '/^ITEM: TIMESTEP/ { n++ } { print }' "$run.line.dump" > /dev/null
frames=$(grep -c '^ITEM: TIMESTEP' "$run.line.dump"); per=$(( $(wc -l < "$run.line.dump") / frames ))
head -n $(( per * (frames / 2) )) "$run.line.dump" > "$work/cut.line.dump"
"$expect" "cut.line.dump: the last frame is at t = .* before the run's end" "$build/wave-velocity" --run "$work/cut" --no-plot
echo "-- one wall force of 1e308"
awk 'NR == 100 { $6 = "1e308" } { print }' "$run.walls.txt" > "$work/huge.walls.txt"
"$expect" "huge.walls.txt:100: .1e308. is not a finite number below 1e100" "$build/wave-velocity" --run "$work/huge" --no-plot
echo "-- paths with spaces or quotes are refused before LIGGGHTS sees them"
"$expect" "--out 'a b/x': paths with spaces" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state "$(dirname "$run")/fcc_Sq0_sigma1e5" --out "a b/x"
"$expect" "--out 'it.s/x'|--out 'it's/x': paths with spaces" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/prepare-fcc.sh" --out "it's/x"
"$expect" "--out 'x; rm': paths with spaces" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/study.sh" --out "x; rm"
[ ! -e "a b" ] && [ ! -e "it's" ]
echo "-- an option without its value"
"$expect" "option --state needs a value" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state
