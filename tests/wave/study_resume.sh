#!/usr/bin/env bash
# study_resume.sh BUILD STUDY EXPECTED STUDY_ARGS...: a second call of the study driver with the same
# study keeps every finished wave (EXPECTED of them) and makes nothing again; a kept wave's V_S are
# drawn again from its records, so a stored velocity.csv that the current postprocessors would not
# write (one made under an older picking rule; here, one with its P-P value altered) is replaced.
set -euo pipefail
build=$1; study=$2; expected=$3; shift 3
root=$(cd "$(dirname "$0")/../.." && pwd)
victim=$(ls "$study"/waves/*.velocity.csv | head -n 1)
cp "$victim" "$study/drawn.velocity.csv"
awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; print; next }
  $c["method"] == "p-p" { $c["V_m_per_s"] = 123.456 } { print }' "$study/drawn.velocity.csv" > "$victim"
! cmp -s "$victim" "$study/drawn.velocity.csv" || { echo "the P-P value of $victim was not altered"; exit 1; }
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/study.sh" --out "$study" "$@" > "$study/rerun.txt"
kept=$(grep -c "kept   $study/waves" "$study/rerun.txt" || true)
echo "kept $kept of $expected waves"
[ "$kept" -eq "$expected" ] && ! grep -q "^  wave   " "$study/rerun.txt"
cmp "$victim" "$study/drawn.velocity.csv" || { echo "the altered $victim was kept"; exit 1; }
redrawn=$(grep -c "not the stored ones" "$study/rerun.txt" || true)
echo "redrawn: $redrawn (1 expected: ${victim%.velocity.csv})"
[ "$redrawn" -eq 1 ] && grep -q "kept   ${victim%.velocity.csv} (its simulation" "$study/rerun.txt"
