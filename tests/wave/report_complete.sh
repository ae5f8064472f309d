#!/usr/bin/env bash
# report_complete.sh STUDY: the report carries the paper's tables (the rough FCC row at 0.1 MPa, the
# state table), its conclusions held against the study, and its figures (Figs. 2, 3, 5-9 and the
# per-wave ones), each a PNG above 15 KB (measured: gnuplot's empty 900x600 canvas with axes and grid is 10 KB).
set -euo pipefail
s=$1
grep -q '| fcc | 1 | 0.1 |' "$s/report.md" || { echo "no rough FCC row at 0.1 MPa in $s/report.md"; exit 1; }
grep -q '| fcc | 1e-06 | 100000 |' "$s/report.md" || { echo "no state table in $s/report.md"; exit 1; }
grep -q '| V_S decreases with increasing surface roughness | holds |' "$s/report.md" ||
  { echo "no conclusion lines in $s/report.md"; exit 1; }
# every state once (the FCC states of all S_q share one folder)
dups=$(grep '^| fcc |' "$s/states.md" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || { echo "$dups state rows repeated in $s/states.md"; exit 1; }
for f in fig2.png fig3.png fig5.png fig6.png fig7.png g0.png forces.png waves/fcc_Sq0_sigma1e5.signals.png \
         waves/fcc_Sq0_sigma1e5.spectrum.png waves/fcc_Sq0_sigma1e5.line.png; do
  test -s "$s/$f" || { echo "missing figure $s/$f"; exit 1; }
  [ "$(stat -c %s "$s/$f")" -gt 15000 ] || { echo "figure $s/$f is nearly empty ($(stat -c %s "$s/$f") bytes)"; exit 1; }
  grep -q "($f)" "$s/report.md" || { echo "figure $f is not in the report"; exit 1; }
done
echo "report with tables, conclusions and figures: $s/report.md"
