#!/usr/bin/env bash
# undamped_check.sh BUILD WORK HELD_DIR: samples.undamped_check_steps, the undamped steps after each
# random stage's saving that must keep its stresses (2,000 at preparation_step 0.15 by default). The
# state is saved before them, so they check it and do not make it. Against the 500-sphere RDP path of
# preparation.rdp_small (HELD_DIR: the paper's study, the same cloud and seed):
#   - the planner scales the check like the servo's relaxation (500 steps at 0.15 are 375 at the
#     compression step 0.2, to one step), plans none at 0 and then tells packing-state not to look for
#     the hold; the paper's study plans 1,500 as before and names neither in the state's inputs;
#   - the path made with 0 (cloud -> 1 kPa -> 0.1 MPa) has every stage's saved spheres identical to
#     the checked path's, byte for byte, writes no .undamped.txt, says so in each stage's log, and its
#     manifests name undamped_check_steps = 0; the paper's study refuses such a state rather than
#     keeping it, naming the key;
#   - packing-state asked for the hold of a state that has none fails, naming the missing file.
# (A bad value: bad_study_files.sh.)
set -euo pipefail
build=$1; work=$2; held=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
status=0
with_check() {  # with_check STEPS FILE: studies/paper.toml with samples.undamped_check_steps = STEPS
  sed -E "s/^(compression_step = .*)$/\1\nundamped_check_steps = $1/" "$root/studies/paper.toml" > "$2"
  grep -q "^undamped_check_steps = $1\$" "$2" || { echo "the edit of studies/paper.toml failed"; exit 1; }
}
with_check 0 "$work/none.toml"
with_check 500 "$work/short.toml"
planned() { sed -n "s/^variable $2 *index \([^ ]*\).*/\1/p" "$1.inputs.liggghts"; }

# planner: the 0.2 MPa compression of the checked 0.1 MPa state
for name in paper short none; do
  study=$work/$name.toml; [ $name = paper ] && study=$root/studies/paper.toml
  "$build/study-plan" random-stage --study "$study" --packing rdp --S_q 0 --stage 2e5 --previous "$held/rdp_sigma1e5" \
    --n 500 --out "$work/plan_$name/s" > /dev/null
done
for expect in "paper 1500" "short 375" "none 0"; do
  set -- $expect
  got=$(planned "$work/plan_$1/s" settle_steps)
  [ "$got" = "$2" ] && echo "ok: $1 plans $got undamped steps at the compression step 0.2" ||
    { echo "$1 plans '$got' undamped steps, expected $2"; status=1; }
done
grep -q "undamped_check = false" "$work/plan_none/s.inputs.toml" && echo "ok: with 0 the acceptance leaves the hold out" ||
  { echo "$work/plan_none/s.inputs.toml does not leave the hold out"; status=1; }
! grep -q "undamped_check" "$work/plan_paper/s.inputs.toml" && echo "ok: the paper's inputs name no undamped check" ||
  { echo "the paper's inputs name the undamped check"; status=1; }
grep -q "^undamped_check_steps = 500" "$work/plan_short/s.inputs.toml" && echo "ok: a shorter check is recorded" ||
  { echo "$work/plan_short/s.inputs.toml does not record undamped_check_steps = 500"; status=1; }

# the path without the check: the same states
bash "$root/scripts/prepare-random.sh" --study "$work/none.toml" --packing rdp --n 500 --sigma 1e5 --out "$work/rdp" > "$work/prepare.log" 2>&1 ||
  { echo "the path without the check failed:"; tail -20 "$work/prepare.log"; exit 1; }
for stage in rdp_sigma1e3_frictionless rdp_sigma1e3 rdp_sigma1e5; do
  state=$work/rdp/$stage
  [ -f "$held/$stage.undamped.txt" ] || { echo "the checked path has no $stage.undamped.txt"; status=1; }
  cmp -s "$state.atoms.dump" "$held/$stage.atoms.dump" && echo "ok: $stage's saved spheres are the checked path's" ||
    { echo "$stage.atoms.dump differs from the checked path's"; status=1; }
  [ ! -e "$state.undamped.txt" ] && grep -q "no undamped check" "$state.log" && echo "ok: $stage has no undamped check and says so" ||
    { echo "$stage: an undamped check was run or not reported"; status=1; }
  grep -q "^undamped_check_steps = 0" "$state.manifest.toml" || { echo "$state.manifest.toml does not name undamped_check_steps = 0"; status=1; }
done

# the paper's study does not take an unchecked state for a checked one
if "$build/study-plan" random-stage --study "$root/studies/paper.toml" --packing rdp --S_q 0 --stage 1e3_frictionless \
     --n 500 --out "$work/rdp/rdp_sigma1e3_frictionless" > "$work/rerun.txt" 2>&1; then
  echo "the paper's study kept the unchecked state ($(cat "$work/rerun.txt"))"; status=1
elif grep -q undamped_check_steps "$work/rerun.txt"; then echo "ok: the paper's study refuses the unchecked state, naming undamped_check_steps"
else echo "the refusal does not name undamped_check_steps: $(cat "$work/rerun.txt")"; status=1; fi

# packing-state asked for the hold of the unchecked 0.1 MPa state (the checked path's acceptance)
if "$build/packing-state" --state "$work/rdp/rdp_sigma1e5" --acceptance "$held/rdp_sigma1e5.manifest.toml" \
     --summary "$work/summary.csv" --forces "$work/forces.csv" > "$work/hold.txt" 2>&1; then
  echo "packing-state accepted a hold that was never checked"; status=1
elif grep -q "rdp_sigma1e5.undamped.txt: no undamped hold was recorded" "$work/hold.txt"; then echo "ok: packing-state names the missing hold: $(tail -1 "$work/hold.txt")"
else echo "packing-state's error does not name the file: $(cat "$work/hold.txt")"; status=1; fi
exit $status
