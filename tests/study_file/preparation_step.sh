#!/usr/bin/env bash
# preparation_step.sh BUILD WORK: samples.preparation_step sets the random preparation's time step as a
# fraction of sqrt(m / k_N(10 sigma' D^2)) and keeps the servo's protocol in physical time: at 0.075 (half
# the default 0.15) the planned step halves (to the planner's 3-digit rounding, 0.5 %) and the steps per
# servo update (relaxed and loose) double (to one step); the manifest records the fraction, and the
# default's manifest does not (so states made before the key existed stay valid). Planner only: no run.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
sed -E 's/^random_seed = (.*)/random_seed = \1\npreparation_step = 0.075/' "$root/studies/paper.toml" > "$work/finer.toml"
! cmp -s "$work/finer.toml" "$root/studies/paper.toml" || { echo "the edit changed nothing"; exit 1; }
for study in "$root/studies/paper.toml" "$work/finer.toml"; do
  out=$work/$(basename "$study" .toml)
  "$build/study-plan" random-stage --study "$study" --packing rdp --S_q 1e-6 --stage 1e3_frictionless --out "$out/s" > /dev/null
done
value() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4 }' "$1/s.inputs.liggghts"; }
status=0
for key in dt chunk chunk_loose; do
  fine=$(value "$work/paper" $key); finer=$(value "$work/finer" $key)
  awk -v k=$key -v a="$fine" -v b="$finer" 'BEGIN {
    want = (k == "dt") ? 0.5 : 2; r = b / a
    ok = (k == "dt") ? (r > want * 0.995 && r < want * 1.005) : (b >= int(a * want) - 1 && b <= a * want + 1)
    printf "%s: %s at 0.15, %s at 0.075 (ratio %.5f, expected %g) %s\n", k, a, b, r, want, ok ? "ok" : "WRONG"
    exit !ok }' || status=1
done
grep -Eq '^preparation_step = 0\.07(5|49)' "$work/finer/s.inputs.toml" && echo "ok: the manifest records preparation_step" ||
  { echo "the manifest of the finer stage has no preparation_step"; status=1; }
! grep -q 'preparation_step' "$work/paper/s.inputs.toml" && echo "ok: the default's manifest is as before" ||
  { echo "the default's manifest records preparation_step"; status=1; }
exit $status
