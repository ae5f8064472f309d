#!/usr/bin/env bash
# reseat_time.sh BUILD WORK STATE: wave.reseat_time sets the random states' damped re-seating before the
# pulse (here the 500-sphere RDP state at 0.1 MPa of preparation.rdp_small). The paper's study plans
# 2 ms, a copy with reseat_time = 1e-3 plans 1 ms: each wave's manifest names its time (so a wave made
# with the other is not reused) and wave-plan's re-seating steps halve (to one step) at the same
# step. Planner only: no wave run. (Out of range: bad_study_files.sh.)
set -euo pipefail
build=$1; work=$2; state=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
status=0
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_time = 1e-3/' "$root/studies/paper.toml" > "$work/shorter.toml"
grep -q '^reseat_time = 1e-3' "$work/shorter.toml" || { echo "the edit of studies/paper.toml failed"; exit 1; }
"$build/critical-timestep" --state "$state" --csv "$work/critical.csv" > /dev/null
planned() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4 }' "$1.plan.liggghts"; }
for study in "$root/studies/paper.toml" "$work/shorter.toml"; do
  out=$work/$(basename "$study" .toml)
  "$build/study-plan" wave --study "$study" --state "$state" --out "$out" > /dev/null
  "$build/wave-plan" --inputs "$out.inputs.toml" --critical "$work/critical.csv" --include "$out.plan.liggghts" > /dev/null
done
for pair in "paper 0.002" "shorter 0.001"; do
  set -- $pair
  if awk -v want="$2" '$1 == "reseat_time" { found = 1; ok = ($3 == want) } END { exit !(found && ok) }' "$work/$1.inputs.toml"; then
    echo "ok: $1's wave manifest has reseat_time = $2"
  else echo "$work/$1.inputs.toml: no reseat_time = $2"; status=1; fi
done
a=$(planned "$work/paper" reseat_steps); b=$(planned "$work/shorter" reseat_steps)
da=$(planned "$work/paper" reseat_dt); db=$(planned "$work/shorter" reseat_dt)
awk -v a="$a" -v b="$b" -v da="$da" -v db="$db" 'BEGIN { ok = a > 0 && da == db && (b >= a / 2 - 1 && b <= a / 2 + 1)
  printf "re-seating: %s steps of %s s at 2 ms, %s steps of %s s at 1 ms: %s\n", a, da, b, db, ok ? "ok" : "WRONG"; exit !ok }' || status=1
exit $status
