#!/usr/bin/env bash
# frictionless_end.sh BUILD WORK HELD_DIR: samples.frictionless_end = "reached" (the paper: "once sigma'
# reached 1 kPa, mu was increased to 0.15") against the default "held", on the 500-sphere RDP path of
# preparation.rdp_small (HELD_DIR, the same cloud and seed). The reached path's frictionless stage
#   - ends at the first update where the jammed packing, with a net contact force below 5 % of the
#     mean, has a mean stress within 3 % of 1 kPa: its saved state has that stress and that force
#     ratio (packing-state's summary), and it ends in fewer servo updates than the held stage;
#   - records frictionless_end = "reached" in its manifest (the held one does not, so the states made
#     before the key stay valid); the paper's study plans the held stage as before (no end_on_reaching);
# and the path after it passes the driver's checks (the 1 kPa and 0.1 MPa states static and within
# 3 % and 1 %), its 0.1 MPa state within the RDP ranges of check_random_ranges.sh; the paper's (held)
# study refuses the reached state instead of keeping it. (A bad value: bad_study_files.sh.)
set -euo pipefail
build=$1; work=$2; held=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
tests=$root/tests
source "$root/scripts/lib.sh"
rm -rf "$work"; mkdir -p "$work"
status=0
study=$work/reached.toml
sed -E 's/^(compression_step = .*)$/\1\nfrictionless_end = "reached"/' "$root/studies/paper.toml" > "$study"
grep -q '^frictionless_end = "reached"' "$study" || { echo "the edit of studies/paper.toml failed"; exit 1; }

# planner: the held stage of the paper's study has no end_on_reaching
"$build/study-plan" random-stage --study "$root/studies/paper.toml" --packing rdp --S_q 0 --stage 1e3_frictionless \
  --n 500 --out "$work/plan_held/rdp_sigma1e3_frictionless" > /dev/null
if grep -q end_on_reaching "$work/plan_held/rdp_sigma1e3_frictionless.inputs.liggghts"; then
  echo "the paper's frictionless stage ends on reaching"; status=1
else echo "ok: the paper's frictionless stage is held as before"; fi

bash "$root/scripts/prepare-random.sh" --study "$study" --packing rdp --n 500 --sigma 1e5 --out "$work/rdp" > "$work/prepare.log" 2>&1 ||
  { echo "the reached path failed:"; tail -20 "$work/prepare.log"; exit 1; }
state=$work/rdp/rdp_sigma1e3_frictionless
grep -Eq "^frictionless_end = ['\"]reached['\"]" "$state.manifest.toml" && echo "ok: the manifest records frictionless_end" ||
  { echo "$state.manifest.toml has no frictionless_end = 'reached'"; status=1; }
! grep -q frictionless_end "$held/rdp_sigma1e3_frictionless.manifest.toml" && echo "ok: the held manifest is as before" ||
  { echo "the held state's manifest names frictionless_end"; status=1; }

# the saved frictionless state: mean stress within 3 % of 1 kPa, net contact force below 5 % of the mean
s="$state.summary.csv"
awk -v xx="$(csv_value "$s" sigma_xx)" -v yy="$(csv_value "$s" sigma_yy)" -v zz="$(csv_value "$s" sigma_zz)" \
    -v u="$(csv_value "$s" unbalanced_force_ratio)" 'BEGIN {
  p = (xx + yy + zz) / 3; ok = p >= 970 && p <= 1030 && u < 0.05
  printf "reached frictionless state: mean stress %.1f Pa (970-1030), net force ratio %.3g (below 0.05): %s\n", p, u, ok ? "ok" : "WRONG"
  exit !ok }' || status=1

# fewer servo updates than the held stage of the same cloud
updates() { grep -o '^servo update [0-9]*' "$1" | tail -1 | grep -o '[0-9]*$'; }
n_reached=$(updates "$state.log"); n_held=$(updates "$held/rdp_sigma1e3_frictionless.log")
awk -v r="$n_reached" -v h="$n_held" 'BEGIN { ok = r > 0 && h > 0 && r < h
  printf "frictionless stage: %d servo updates reached against %d held: %s\n", r, h, ok ? "ok" : "WRONG"; exit !ok }' || status=1

"$tests/check_random_ranges.sh" "$work/rdp/rdp_sigma1e5.summary.csv" rdp || status=1

# a rerun of the held study over the reached state refuses it rather than keeping it
if "$build/study-plan" random-stage --study "$root/studies/paper.toml" --packing rdp --S_q 0 --stage 1e3_frictionless \
     --n 500 --out "$state" > "$work/rerun.txt" 2>&1; then
  echo "the held study kept the reached state ($(cat "$work/rerun.txt"))"; status=1
elif grep -q frictionless_end "$work/rerun.txt"; then echo "ok: the held study refuses the reached state, naming frictionless_end"
else echo "the refusal does not name frictionless_end: $(cat "$work/rerun.txt")"; status=1; fi
exit $status
