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
source "$(dirname "$0")/step_checks.sh"
status=0
scaled dt "$(planned "$work/paper/s" dt)" "$(planned "$work/finer/s" dt)" 0.5 || status=1
for key in chunk chunk_loose; do
  scaled $key "$(planned "$work/paper/s" $key)" "$(planned "$work/finer/s" $key)" 2 || status=1
done
step_recorded "$work/finer/s" '0\.07(5|49)' || status=1
step_not_recorded "$work/paper/s" || status=1
exit $status
