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
value() { awk -v k="$3" '$1 == "variable" && $2 == k { print $4 }' "$1/$2.inputs.liggghts"; }
status=0
for key in dt chunk settle_steps; do
  coarse=$(value "$work/paper" s $key); fine=$(value "$work/finer" s $key)
  awk -v k=$key -v a="$coarse" -v b="$fine" 'BEGIN {
    want = (k == "dt") ? 0.2 / 0.15 : 0.15 / 0.2; r = a / b
    ok = (k == "dt") ? (r > want * 0.995 && r < want * 1.005) : (a >= b * want - 1 && a <= b * want + 1)
    printf "%s: %s at 0.2, %s at 0.15 (ratio %.5f, expected %.5f) %s\n", k, a, b, r, want, ok ? "ok" : "WRONG"
    exit !ok }' || status=1
done
for key in dt chunk chunk_loose settle_steps; do
  a=$(value "$work/paper" start $key); b=$(value "$work/finer" start $key)
  [ "$a" = "$b" ] && echo "ok: the start's $key is preparation_step's in both ($a)" || { echo "the start's $key differs: $a against $b"; status=1; }
done
grep -Eq '^preparation_step = 0\.2' "$work/paper/s.inputs.toml" && echo "ok: the compression's manifest records its step" ||
  { echo "the manifest of the 0.2 compression has no preparation_step"; status=1; }
! grep -q 'preparation_step' "$work/finer/s.inputs.toml" && echo "ok: at 0.15 the manifest is as before" ||
  { echo "the 0.15 compression's manifest records preparation_step"; status=1; }
exit $status
