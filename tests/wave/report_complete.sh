#!/usr/bin/env bash
# report_complete.sh STUDY: the report carries the table (the rough FCC row at 0.1 MPa) and its figures.
set -euo pipefail
s=$1
grep -q '| fcc | 1 | 0.1 |' "$s/report.md"
for f in g0.png forces.png waves/fcc_Sq0_sigma1e5.signals.png waves/fcc_Sq0_sigma1e5.spectrum.png waves/fcc_Sq0_sigma1e5.line.png; do
  test -s "$s/$f" || { echo "missing figure $s/$f"; exit 1; }
done
echo "report with table and figures: $s/report.md"
