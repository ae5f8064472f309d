#!/usr/bin/env bash
# check_pvd.sh RUN: RUN.pvd lists every RUN_<step>.vtu once, in order, with time (step - step0) dt.
set -euo pipefail
run=$1
files=$(ls "${run}"_*.vtu | wc -l)
entries=$(grep -c '<DataSet ' "$run.pvd")
step0=$(awk '$1 == "step0" { print $2 }' "$run.wave.txt"); dt=$(awk '$1 == "dt" { print $2 }' "$run.wave.txt")
echo "$files snapshots, $entries entries in $run.pvd"
[ "$files" -ge 5 ] && [ "$files" -eq "$entries" ] || exit 1
grep -o 'timestep="[^"]*" part="0" file="[^"]*"' "$run.pvd" | sed 's/timestep="\([^"]*\)".*_\([0-9]*\)\.vtu"/\1 \2/' |
  awk -v s0="$step0" -v dt="$dt" '{ t = ($2 - s0) * dt; if ((t - $1) > 1e-12 || ($1 - t) > 1e-12 || $1 <= last) { print "bad entry: " $0; bad = 1 } last = $1 } END { exit bad }'
