#!/usr/bin/env bash
# compression_step.sh BUILD WORK STATE: samples.compression_step sets the step of the stages that compress
# a saved static state (here the 500-sphere RDP state at 0.1 MPa, to 0.2 MPa) and leaves the start to
# preparation_step. The paper's study (compression_step 0.2) against the same study at 0.15: the planned
# step of the 0.2 MPa stage grows by 0.2 / 0.15 (to the planner's 3-digit rounding, 0.5 %), its steps per
# servo update and its undamped check shrink by 0.15 / 0.2 (the same physical times, to one step); its
# manifest records the stage's step as preparation_step, the 0.15 one's does not; the 1 kPa frictionless
# start of both studies is planned alike. Planner only: no run.
set -euo pipefail
build=$1; work=$2; state=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
grep -q '^compression_step = 0.2 ' "$root/studies/paper.toml" || { echo "studies/paper.toml has no compression_step = 0.2"; exit 1; }
sed -E 's/^compression_step = 0.2 /compression_step = 0.15/' "$root/studies/paper.toml" > "$work/finer.toml"
! cmp -s "$work/finer.toml" "$root/studies/paper.toml" || { echo "the edit changed nothing"; exit 1; }
for study in "$root/studies/paper.toml" "$work/finer.toml"; do
  out=$work/$(basename "$study" .toml)
  "$build/study-plan" random-stage --study "$study" --packing rdp --S_q 0 --stage 2e5 --previous "$state" --n 500 \
    --out "$out/s" > /dev/null
  "$build/study-plan" random-stage --study "$study" --packing rdp --S_q 0 --stage 1e3_frictionless --out "$out/start" > /dev/null
done
source "$(dirname "$0")/step_checks.sh"
status=0
# from the 0.15 plan to the 0.2 one
scaled dt "$(planned "$work/finer/s" dt)" "$(planned "$work/paper/s" dt)" "$(awk 'BEGIN { print 0.2 / 0.15 }')" || status=1
for key in chunk settle_steps; do
  scaled $key "$(planned "$work/finer/s" $key)" "$(planned "$work/paper/s" $key)" 0.75 || status=1
done
for key in dt chunk chunk_loose settle_steps; do
  a=$(planned "$work/paper/start" $key); b=$(planned "$work/finer/start" $key)
  [ "$a" = "$b" ] && echo "ok: the start's $key is preparation_step's in both ($a)" || { echo "the start's $key differs: $a against $b"; status=1; }
done
step_recorded "$work/paper/s" '0\.2' || status=1
step_not_recorded "$work/finer/s" || status=1
exit $status
