#!/usr/bin/env bash
# no_arrival.sh BUILD STUDY DIR: a wave whose receiver sees nothing (no P-P arrival, so no transit
# time to window a spectrum with) is a result, not a failure: wave-spectrum writes its cut-off record
# as not resolved, saying why, and removes a spectrum of an earlier run under the name; the study's
# postprocessing collects it with empty P-P and cut-off cells and leaves it out of Fig. 7 by name.
set -euo pipefail
build=$1; study=$2; dir=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$dir"; mkdir -p "$dir"
cp -r "$study" "$dir/study"
w=$dir/study/waves/fcc_Sq0_sigma1e5
# the receiver wall's forces held at their first recorded values (columns found by their header names)
awk 'NR == 1 { for (i = 2; i <= NF; ++i) if ($i ~ /^F_top_/) top[i - 1] = 1; print; next }
     /^#/ { print; next }
     !seen { for (i in top) first[i] = $i; seen = 1 }
     { for (i in top) $i = first[i]; print }' "$w.walls.txt" > "$w.walls.new"
mv "$w.walls.new" "$w.walls.txt"
status=0; "$build/wave-velocity" --run "$w" --no-plot > "$dir/velocity.txt" || status=$?
[ "$status" -eq 3 ] || { echo "FAIL: wave-velocity exit $status on a silent receiver (3 expected)"; exit 1; }
status=0; "$build/wave-spectrum" --run "$w" > "$dir/spectrum.txt" || status=$?
[ "$status" -eq 3 ] || { echo "FAIL: wave-spectrum exit $status without an arrival (3 expected)"; exit 1; }
grep -q '^,,,0.1,not resolved: no P-P transit time' "$w.cutoff.csv" ||
  { echo "FAIL: the cut-off record does not say why"; cat "$w.cutoff.csv"; exit 1; }
[ ! -e "$w.spectrum.csv" ] && [ ! -e "$w.spectrum.png" ] ||
  { echo "FAIL: the earlier run's spectrum is still there"; exit 1; }
bash "$root/scripts/study-postprocess.sh" "$dir/study"
row=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "fcc" && $c["S_q"] == "0" && $c["sigma"] == "1e5" { print $c["V_pp"] "," $c["cutoff_Hz"] "," $c["V_dl"] }' "$dir/study/results.csv")
[ "$row" = ",,546.02227" ] || { echo "FAIL: results.csv row (V_pp, cutoff_Hz, V_dl) is '$row', expected ',,546.02227'"; exit 1; }
grep -A2 'Left out of Fig. 7' "$dir/study/figures.md" | grep -q 'fcc_Sq0_sigma1e5: not resolved: no P-P transit' ||
  { echo "FAIL: figures.md does not name the wave left out of Fig. 7"; cat "$dir/study/figures.md"; exit 1; }
echo "a wave without an arrival: collected with V_dl $(echo "$row" | cut -d, -f3) m/s, no P-P and no cut-off, named as left out of Fig. 7"
