#!/usr/bin/env bash
# fit_compare.sh BUILD WORK: fit-compare on made-up results (differences known by construction): the
# worst difference over trials, states and methods is found and placed, the mean per state is the
# trials' mean, a state a trial lacks and a velocity without an answer are counted, not taken for
# agreement, and the verdict follows the limit.
set -euo pipefail
build=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work"
header=packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,500,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,300,290,,2e4" > ref.csv
# trial a: fcc +0.2 % / -0.4 %, rdp -1.5 % / +0.5 %; trial b: fcc -0.2 % / no answer, rdp +0.5 % / +0.5 %
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,501,507.96,,1e5" "rdp,5e-7,1e5,0,0.57,6,295.5,291.45,,2e4" > a.csv
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,499,,,1e5" "rdp,5e-7,1e5,0,0.57,6,301.5,291.45,,2e4" > b.csv
"$build/fit-compare" --reference ref.csv --trials a.csv b.csv --out fit > out.txt
cat out.txt
fail() { echo "FAIL: $1"; exit 1; }
grep -q 'worst -1.500 % (rdp S_q 5e-7 sigma. 1e5 V_pp (a.csv)), 1 without an answer: NOT within the 1 % limit' out.txt ||
  fail "the worst case, its place or the verdict"
grep -q 'fcc S_q 0 sigma. 1e5 V_dl: no answer in b.csv' out.txt || fail "the missing answer is not named"
# the mean of rdp's P-P differences: (-1.5 % + 0.5 %) / 2 = -0.5 %
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "rdp" && $c["method"] == "V_pp" { m = $c["mean_difference"]; exit !(m > -0.00501 && m < -0.00499) }' fit.csv ||
  fail "the mean difference of rdp V_pp is not -0.5 %"
# within a 2 % limit only when every state has its answers: not here (b lacks fcc V_dl)
"$build/fit-compare" --reference ref.csv --trials a.csv b.csv --limit 0.02 --out fit2 | grep -q 'NOT within the 2 % limit' ||
  fail "a missing answer passed"
"$build/fit-compare" --reference ref.csv --trials a.csv --limit 0.02 --out fit3 | grep -q ': within the 2 % limit' ||
  fail "trial a alone is within 2 %"
# a trial lacking a state altogether is named
head -2 a.csv > c.csv
"$build/fit-compare" --reference ref.csv --trials c.csv --out fit4 | grep -q 'rdp S_q 5e-7 sigma. 1e5 V_pp: no answer in c.csv' ||
  fail "a missing state is not named"
echo "fit-compare: worst case, mean, missing answers and the verdict as constructed"
