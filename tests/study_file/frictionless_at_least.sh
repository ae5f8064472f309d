#!/usr/bin/env bash
# frictionless_at_least.sh BUILD WORK REACHED_WORK: samples.frictionless_end = "at_least" (the paper's
# "once sigma' reached 1 kPa" read as a threshold) against "reached", on the 500-sphere RDP path that
# study_file.frictionless_end made in REACHED_WORK (the same cloud and seed, 1 rank: deterministic).
# The at_least path's frictionless stage
#   - follows the reached stage's trajectory update by update (only the end differs), and ends at the
#     first update where the jammed packing, with a net contact force below 5 % of the mean, has a
#     mean stress of at least 1 kPa less 3 %: its saved state has that stress and that force ratio, and
#     it ends no later than the reached stage (whose condition implies its own);
#   - records frictionless_end = "at_least" in its manifest, and a study asking for "reached" refuses it;
# and the path after it passes the driver's checks, its 0.1 MPa state within the RDP ranges of
# check_random_ranges.sh.
set -euo pipefail
build=$1; work=$2; reached=$3/rdp
root=$(cd "$(dirname "$0")/../.." && pwd)
tests=$root/tests
source "$root/scripts/lib.sh"
rm -rf "$work"; mkdir -p "$work"
status=0
study=$work/at_least.toml
sed -E 's/^(compression_step = .*)$/\1\nfrictionless_end = "at_least"/' "$root/studies/paper.toml" > "$study"
grep -q '^frictionless_end = "at_least"' "$study" || { echo "the edit of studies/paper.toml failed"; exit 1; }
[ -f "$reached/rdp_sigma1e3_frictionless.log" ] || { echo "no reached path in $reached (study_file.frictionless_end)"; exit 1; }

bash "$root/scripts/prepare-random.sh" --study "$study" --packing rdp --n 500 --sigma 1e5 --out "$work/rdp" > "$work/prepare.log" 2>&1 ||
  { echo "the at_least path failed:"; tail -20 "$work/prepare.log"; exit 1; }
state=$work/rdp/rdp_sigma1e3_frictionless
grep -Eq "^frictionless_end = ['\"]at_least['\"]" "$state.manifest.toml" && echo "ok: the manifest records frictionless_end" ||
  { echo "$state.manifest.toml has no frictionless_end = 'at_least'"; status=1; }

# the saved frictionless state: mean stress at least 970 Pa, net contact force below 5 % of the mean
s="$state.summary.csv"
awk -v xx="$(csv_value "$s" sigma_xx)" -v yy="$(csv_value "$s" sigma_yy)" -v zz="$(csv_value "$s" sigma_zz)" \
    -v u="$(csv_value "$s" unbalanced_force_ratio)" 'BEGIN {
  p = (xx + yy + zz) / 3; ok = p >= 970 && u < 0.05
  printf "at_least frictionless state: mean stress %.1f Pa (at least 970), net force ratio %.3g (below 0.05): %s\n", p, u, ok ? "ok" : "WRONG"
  exit !ok }' || status=1

# the same trajectory as the reached stage up to its own end, and an end no later than that one's
updates() { grep -o '^servo update [0-9]*' "$1" | tail -1 | grep -o '[0-9]*$'; }
n_at_least=$(updates "$state.log"); n_reached=$(updates "$reached/rdp_sigma1e3_frictionless.log")
awk -v a="$n_at_least" -v r="$n_reached" 'BEGIN { ok = a > 0 && r > 0 && a <= r
  printf "frictionless stage: %d servo updates at_least against %d reached: %s\n", a, r, ok ? "ok" : "WRONG"; exit !ok }' || status=1
grep '^servo update' "$state.log" | sed '$d' > "$work/at_least.updates"
grep '^servo update' "$reached/rdp_sigma1e3_frictionless.log" | head -n "$(wc -l < "$work/at_least.updates")" > "$work/reached.updates"
if [ -s "$work/at_least.updates" ] && cmp -s "$work/at_least.updates" "$work/reached.updates"; then
  echo "ok: the $(wc -l < "$work/at_least.updates") progress lines before the end are the reached stage's"
else echo "the at_least stage's trajectory is not the reached stage's before its end"; status=1; fi

"$tests/check_random_ranges.sh" "$work/rdp/rdp_sigma1e5.summary.csv" rdp || status=1

# a study asking for "reached" refuses the at_least state rather than keeping it
sed 's/^frictionless_end = "at_least"/frictionless_end = "reached"/' "$study" > "$work/reached.toml"
if "$build/study-plan" random-stage --study "$work/reached.toml" --packing rdp --S_q 0 --stage 1e3_frictionless \
     --n 500 --out "$state" > "$work/rerun.txt" 2>&1; then
  echo "the reached study kept the at_least state ($(cat "$work/rerun.txt"))"; status=1
elif grep -q frictionless_end "$work/rerun.txt"; then echo "ok: the reached study refuses the at_least state, naming frictionless_end"
else echo "the refusal does not name frictionless_end: $(cat "$work/rerun.txt")"; status=1; fi
exit $status
