#!/usr/bin/env bash
# reseat_time.sh BUILD WORK STATE: wave.reseat_time sets the random states' damped re-seating before the
# pulse (here the 500-sphere RDP state at 0.1 MPa of preparation.rdp_small). The paper's study plans
# 2 ms, a copy with reseat_time = 1e-3 plans 1 ms: each wave's manifest names its time (so a wave made
# with the other is not reused) and wave-plan's re-seating steps halve (to one step) at the same
# step. A copy with reseat_damping_time = 1e-4 plans that tau (and the steps of half the critical step
# it allows): its manifest names it, the default's does not (the waves made before the key existed stay
# the same inputs), and study-plan refuses to take one wave for the other.
# Planner only: no wave run. (Out of range: bad_study_files.sh.)
set -euo pipefail
build=$1; work=$2; state=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
status=0
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_time = 1e-3/' "$root/studies/paper.toml" > "$work/shorter.toml"
grep -q '^reseat_time = 1e-3' "$work/shorter.toml" || { echo "the edit of studies/paper.toml failed"; exit 1; }
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_damping_time = 1e-4/' "$root/studies/paper.toml" > "$work/milder.toml"
grep -q '^reseat_damping_time = 1e-4' "$work/milder.toml" || { echo "the edit of studies/paper.toml failed"; exit 1; }
"$build/critical-timestep" --state "$state" --csv "$work/critical.csv" > /dev/null
planned() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4 }' "$1.plan.liggghts"; }
for study in "$root/studies/paper.toml" "$work/shorter.toml" "$work/milder.toml"; do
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
# the damping time: named by the milder study's manifest only, planned as tau, at the same step
tau_default=$(planned "$work/paper" reseat_tau); tau_milder=$(planned "$work/milder" reseat_tau)
dm=$(planned "$work/milder" reseat_dt); sm=$(planned "$work/milder" reseat_steps)
if ! grep -q reseat_damping_time "$work/paper.inputs.toml" && grep -q '^reseat_damping_time = 0.0001' "$work/milder.inputs.toml"; then
  echo "ok: only the milder study's wave manifest names reseat_damping_time (0.0001)"
else echo "reseat_damping_time: paper $(grep -c reseat_damping_time "$work/paper.inputs.toml") lines, milder: $(grep reseat_damping_time "$work/milder.inputs.toml")"; status=1; fi
awk -v a="$tau_default" -v b="$tau_milder" -v da="$da" -v dm="$dm" -v sa="$a" -v sm="$sm" 'BEGIN {
  ok = a == 2e-5 && b == 1e-4 && dm == da && sm == sa
  printf "damping time: tau %s s by default, %s s milder, at %s s steps (%s of them): %s\n", a, b, dm, sm, ok ? "ok" : "WRONG"; exit !ok }' || status=1
# a wave made with one tau (finished: its inputs become its manifest) is not taken for one with the other
"$build/study-plan" finish --result "$work/milder"
if "$build/study-plan" wave --study "$root/studies/paper.toml" --state "$state" --out "$work/milder" > "$work/refused.txt" 2>&1; then
  echo "the milder wave was taken for the paper's: $(cat "$work/refused.txt")"; status=1
elif grep -q reseat_damping_time "$work/refused.txt"; then echo "ok: the milder wave is refused for the paper's study, the difference named"
else echo "refused without naming reseat_damping_time: $(cat "$work/refused.txt")"; status=1; fi
exit $status
