#!/usr/bin/env bash
# records_report.sh BUILD STUDY DIR: a study's records (bench/paper_records.sh: summaries, manifests,
# velocities, cut-offs, the Fig. 9 states' contact forces; no traces) give, through
# scripts/study-postprocess.sh --records, the same results.csv, G0 table and fits, state table, force
# fractions and conclusions as the study itself, byte for byte; the wave figures whose traces are not
# in the records are left out and named in the report, and none is linked that is not there. A
# rerun refreshes them from the same results and refuses to overwrite a part made from another.
set -euo pipefail
build=$1; study=$2; dir=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$dir"; mkdir -p "$dir"
bash "$root/bench/paper_records.sh" --run "$study" --to "$dir/records"
bash "$root/scripts/study-postprocess.sh" "$dir/records" --records
for f in results.csv g0.csv g0.fits.csv states.md forces.fractions.csv conclusions.md; do
  cmp "$study/$f" "$dir/records/$f" || { echo "FAIL: $f from the records differs from the study's"; exit 1; }
done
grep -q 'fcc_Sq0_sigma1e5.signals.csv' "$dir/records/report.md" ||
  { echo "FAIL: the report does not name the traces left out"; exit 1; }
# every image the report links exists
grep -o '([a-zA-Z0-9_./-]*\.png)' "$dir/records/report.md" | tr -d '()' | while read -r png; do
  [ -s "$dir/records/$png" ] || { echo "FAIL: the report links $png, which is not there"; exit 1; }
done
# the study itself, without --records, refuses a folder of records (the traces are not there)
if bash "$root/scripts/study-postprocess.sh" "$dir/records" > "$dir/strict.txt" 2>&1; then
  echo "FAIL: a records folder passed as a whole study"; exit 1
fi
grep -q 'line_traces.csv' "$dir/strict.txt" || { echo "FAIL: the strict error names no file"; cat "$dir/strict.txt"; exit 1; }
# a rerun refreshes the records from the same results, and refuses to replace a part made otherwise
bash "$root/bench/paper_records.sh" --run "$study" --to "$dir/records" > /dev/null
m=$dir/records/waves/fcc_Sq0_sigma1e5.manifest.toml
echo "# another result" >> "$m"; cp "$m" "$dir/changed.toml"
if bash "$root/bench/paper_records.sh" --run "$study" --to "$dir/records" > "$dir/rerun.txt" 2>&1; then
  echo "FAIL: a part on record from another result was overwritten"; exit 1
fi
grep -q 'not overwritten' "$dir/rerun.txt" && cmp -s "$m" "$dir/changed.toml" ||
  { echo "FAIL: the refusal names no part or the record changed"; cat "$dir/rerun.txt"; exit 1; }
echo "records reproduce the study's tables and conclusions; $(grep -c '^- `' "$dir/records/figures.md") wave records named as left out"
