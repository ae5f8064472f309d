#!/usr/bin/env bash
# study_jobs.sh BUILD WORK: study.sh --jobs 2 runs the study's paths two at a time and gives the results
# of the one-at-a-time run (each path alone is deterministic on one rank): the same results.csv to every
# digit on a small two-path FCC study; and when one path fails (a file of a wave's name that the workflow
# did not make), the other path still finishes and is kept, and the driver exits non-zero naming the
# failed path.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
args=(--packings fcc --S_q "0 1e-6" --sigma 1e5 --layers-z 20 --dt 2e-8 --vtk-dt 0)
export LIGGGHTS_ROUGH_BUILD=$build
bash "$root/scripts/study.sh" "$root/studies/paper.toml" --out "$work/one" "${args[@]}" > "$work/one.txt"
bash "$root/scripts/study.sh" "$root/studies/paper.toml" --out "$work/two" "${args[@]}" --jobs 2 > "$work/two.txt"
grep -q '^study: 2 path(s), up to 2 at once' "$work/two.txt" || { echo "FAIL: --jobs 2 did not run two paths at once"; exit 1; }
grep -q '^\[fcc S_q=1e-6\] .*V_S p-p' "$work/two.txt" || { echo "FAIL: the lines are not prefixed with their path"; exit 1; }
cmp "$work/one/results.csv" "$work/two/results.csv" || { echo "FAIL: --jobs 2 changed results.csv"; diff "$work/one/results.csv" "$work/two/results.csv"; exit 1; }
echo "ok: results.csv of --jobs 2 is the one-at-a-time run's ($(($(wc -l < "$work/two/results.csv") - 1)) rows)"

mkdir -p "$work/bad/waves"
cp "$work/two/study.toml" "$work/bad/study.toml"
echo "a user's file" > "$work/bad/waves/fcc_Sq1e-6_sigma1e5.log"
if bash "$root/scripts/study.sh" "$root/studies/paper.toml" --out "$work/bad" "${args[@]}" --jobs 2 > "$work/bad.txt" 2>&1; then
  echo "FAIL: a failed path did not fail the study"; exit 1
fi
grep -q 'path fcc S_q=1e-6 failed' "$work/bad.txt" || { echo "FAIL: the failed path is not named: $(tail -3 "$work/bad.txt")"; exit 1; }
[ -f "$work/bad/waves/fcc_Sq0_sigma1e5.manifest.toml" ] || { echo "FAIL: the other path did not finish"; exit 1; }
[ "$(cat "$work/bad/waves/fcc_Sq1e-6_sigma1e5.log")" = "a user's file" ] || { echo "FAIL: the user's file was touched"; exit 1; }
echo "ok: the failed path is named, the other finished, the user's file is untouched"
