#!/usr/bin/env bash
# unstable_step.sh BUILD DIR: a preparation step far above the critical one (8e-6 s against the planned
# 8.3e-7 s for 500 spheres at 1 kPa; the undamped critical step of such packings is 3.2e-6 s,
# docs/critical_timestep.md) is caught by the preparation deck's guard: the stage stops within its first
# servo updates (not at max_chunks, 4,000 updates), names the cause in STATE.unstable.txt and saves no
# state. The guard's trigger is physical (spheres lost through the walls, or an overlap of 5 % of D), so
# the planned step of the same stage must not trigger it.
set -uo pipefail
build=$1; dir=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$dir"; mkdir -p "$dir"
state=$dir/rdp_sigma1e3_frictionless
"$build/study-plan" random-stage --study "$root/studies/paper.toml" --packing rdp --S_q 0 --stage 1e3_frictionless \
  --path 1e3_frictionless --n 500 --out "$state" > /dev/null || exit 1
run() {  # run NAME [LIGGGHTS ARGS...]
  local name=$1; shift
  "$build/liggghts-rough" -in "$root/decks/prepare_random.liggghts" -log "$dir/$name.log" -echo none \
    -var deckdir "$root/decks" -var inputs "$state.inputs.liggghts" -var state "$dir/$name" "$@" > "$dir/$name.screen" 2>&1
}
run unstable -var dt 8e-6
cat "$dir/unstable.unstable.txt" 2>/dev/null || { echo "FAIL: no unstable.txt"; tail -3 "$dir/unstable.screen"; exit 1; }
grep -q "unstable integration" "$dir/unstable.unstable.txt" || { echo "FAIL: cause not named"; exit 1; }
[ ! -f "$dir/unstable.restart" ] || { echo "FAIL: a state was saved"; exit 1; }
updates=$(grep -c "^Loop time" "$dir/unstable.log")
[ "$updates" -le 20 ] || { echo "FAIL: stopped only after $updates servo updates"; exit 1; }
echo "stopped after $updates servo update(s)"
# the planned step, the whole stage (the loose phase, the overshoot at jamming, the servo): no false alarm
run stable
[ ! -f "$dir/stable.unstable.txt" ] || { echo "FAIL: the planned step tripped the guard: $(cat "$dir/stable.unstable.txt")"; exit 1; }
[ -f "$dir/stable.restart" ] || { echo "FAIL: the planned stage saved no state"; tail -3 "$dir/stable.screen"; exit 1; }
echo "planned step: the stage finished without the guard ($(grep -c "^Loop time" "$dir/stable.log") runs)"
