#!/usr/bin/env bash
# kill_cleanup.sh BUILD WORK: no child outlives its script, whatever signal ends it: a random preparation
# killed with SIGKILL while LIGGGHTS runs leaves no LIGGGHTS and no progress watcher behind.
set -uo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/prepare-random.sh" --packing rlp --n 500 --sigma 1e5 --out "$work/k" > "$work/out.txt" 2>&1 &
script=$!
for i in $(seq 1 60); do pgrep -f "liggghts-rough.*$work/k" > /dev/null && break; sleep 0.5; done
pgrep -f "liggghts-rough.*$work/k" > /dev/null || { echo "LIGGGHTS never started"; cat "$work/out.txt"; exit 1; }
kill -9 $script
sleep 3
left=$(pgrep -af "$work/k" || true)
if [ -n "$left" ]; then echo "left running after SIGKILL of the script:"; echo "$left"; pkill -f "$work/k"; exit 1; fi
echo "SIGKILL of prepare-random.sh: no LIGGGHTS, no watcher left"
