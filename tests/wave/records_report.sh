#!/usr/bin/env bash
# records_report.sh BUILD STUDY DIR: a study's records (bench/paper_records.sh: summaries, manifests,
# velocities, cut-offs, the Fig. 9 states' contact forces, the traces of Figs. 5-7 at plot resolution)
# give, through scripts/study-postprocess.sh --records, the same results.csv, G0 table and fits, state
# table, force fractions and conclusions as the study itself, byte for byte, and Figs. 5-7 from points
# of the study's own; a wave figure whose trace is not in the records is left out and named in the
# report, and no image is linked that is not there. A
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
# Figs. 5-7 are drawn from the traces the records keep at plot resolution: every curve point of the
# records' tables is one of the study's own (the same digits), and there are fewer of them
for fig in fig5.png fig6.png fig7.png; do
  [ -s "$dir/records/$fig" ] || { echo "FAIL: $fig not drawn from the records"; exit 1; }
done
for table in fig6.csv fig7.csv fig7_cutoffs.csv; do
  if grep -vxFf "$study/$table" "$dir/records/$table" | grep -q .; then
    echo "FAIL: $table from the records has points that are not the study's"; exit 1
  fi
done
[ "$(wc -l < "$dir/records/fig6.csv")" -lt "$(wc -l < "$study/fig6.csv")" ] ||
  { echo "FAIL: the records' Fig. 6 traces are not reduced"; exit 1; }
cmp -s "$study/fig7_cutoffs.csv" "$dir/records/fig7_cutoffs.csv" || { echo "FAIL: Fig. 7's cut-offs differ"; exit 1; }
# a trace the records do not hold is left out of its figure and named in the report
mkdir -p "$dir/partial"; cp -r "$dir/records/." "$dir/partial"; rm "$dir/partial/waves/fcc_Sq0_sigma1e5.signals.csv"
bash "$root/scripts/study-postprocess.sh" "$dir/partial" --records > /dev/null
grep -q 'fcc_Sq0_sigma1e5.signals.csv' "$dir/partial/report.md" ||
  { echo "FAIL: the report does not name the trace left out"; exit 1; }
# every image the report links exists
grep -o '([a-zA-Z0-9_./-]*\.png)' "$dir/records/report.md" | tr -d '()' | while read -r png; do
  [ -s "$dir/records/$png" ] || { echo "FAIL: the report links $png, which is not there"; exit 1; }
done
# the study itself, without --records, refuses a folder of records (records.md says what it is)
if bash "$root/scripts/study-postprocess.sh" "$dir/records" > "$dir/strict.txt" 2>&1; then
  echo "FAIL: a records folder passed as a whole study"; exit 1
fi
grep -q 'folder of records' "$dir/strict.txt" || { echo "FAIL: the strict error does not say why"; cat "$dir/strict.txt"; exit 1; }
# a cut trace is refused when it would be kept, naming the file, and the records keep what they had
mkdir -p "$dir/cut/waves"; cp "$study/study.toml" "$dir/cut/"
for f in "$study"/waves/fcc_Sq0_sigma1e5.*; do cp "$f" "$dir/cut/waves/"; done
sig=$dir/cut/waves/fcc_Sq0_sigma1e5.signals.csv
head -c $(( $(wc -c < "$sig") / 2 )) "$sig" > "$sig.cut"; mv "$sig.cut" "$sig"
cp "$dir/records/waves/fcc_Sq0_sigma1e5.signals.csv" "$dir/kept.csv"
if "$build/paper-figures" --study "$dir/cut/study.toml" --dir "$dir/cut" --keep "$dir/records/waves" > "$dir/cut.txt" 2>&1; then
  echo "FAIL: a cut trace was kept"; exit 1
fi
grep -q 'fcc_Sq0_sigma1e5.signals.csv' "$dir/cut.txt" && cmp -s "$dir/kept.csv" "$dir/records/waves/fcc_Sq0_sigma1e5.signals.csv" ||
  { echo "FAIL: the refusal names no file or the kept trace changed"; cat "$dir/cut.txt"; exit 1; }
# a rerun refreshes the records from the same results, and refuses to replace a part made otherwise
bash "$root/bench/paper_records.sh" --run "$study" --to "$dir/records" > /dev/null
m=$dir/records/waves/fcc_Sq0_sigma1e5.manifest.toml
echo "# another result" >> "$m"; cp "$m" "$dir/changed.toml"
if bash "$root/bench/paper_records.sh" --run "$study" --to "$dir/records" > "$dir/rerun.txt" 2>&1; then
  echo "FAIL: a part on record from another result was overwritten"; exit 1
fi
grep -q 'not overwritten' "$dir/rerun.txt" && cmp -s "$m" "$dir/changed.toml" ||
  { echo "FAIL: the refusal names no part or the record changed"; cat "$dir/rerun.txt"; exit 1; }
echo "records reproduce the study's tables, conclusions and Figs. 5-7 ($(wc -l < "$dir/records/fig6.csv") of $(wc -l < "$study/fig6.csv") Fig. 6 rows kept); a trace removed is named as left out"
