#!/usr/bin/env bash
# fit_compare.sh BUILD WORK: fit-compare on made-up results (differences known by construction): the
# worst difference over trials, states and methods and the worst mean over trials are found and
# placed, the mean per state is the trials' mean, a state a trial lacks and a velocity without an
# answer are counted, not taken for agreement, a state without a reference value is left out, and
# both verdicts follow the limit. With several references, a state's reference is the mean of those
# that answer it (their spread beside it), the first naming the states, and a file given twice is
# refused. Each mean has its standard error (the trials' spread over sqrt(answers), with the
# reference mean's in quadrature), and a mean beyond the limit is called resolved only when it misses
# by more than two of them. --packings leaves the other packings' states out.
set -euo pipefail
build=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work"
header=packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,500,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,300,290,,2e4" > ref.csv
# trial a: fcc +0.2 % / -0.4 %, rdp -1.5 % / +0.5 %; trial b: fcc -0.2 % / no answer, rdp +1 % / +0.5 %
# (means: fcc 0 % / -0.4 %, rdp -0.25 % / +0.5 %); trial d: b with its fcc dL/dt answered (0 %)
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,501,507.96,,1e5" "rdp,5e-7,1e5,0,0.57,6,295.5,291.45,,2e4" > a.csv
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,499,,,1e5" "rdp,5e-7,1e5,0,0.57,6,303,291.45,,2e4" > b.csv
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,499,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,303,291.45,,2e4" > d.csv
"$build/fit-compare" --reference ref.csv --trials a.csv b.csv --out fit > out.txt
cat out.txt
fail() { echo "FAIL: $1"; exit 1; }
grep -q '1 without an answer, 0 without a reference value; worst mean +0.500 % (rdp S_q 5e-7 sigma. 1e5 V_dl (mean of 2)): NOT within the 1 % limit; worst trial -1.500 % (rdp S_q 5e-7 sigma. 1e5 V_pp (a.csv)): NOT within it' out.txt ||
  fail "the worst mean, the worst case, their places or the verdicts"
grep -q 'fcc S_q 0 sigma. 1e5 V_dl: no answer in b.csv' out.txt || fail "the missing answer is not named"
grep -q '^fcc  worst mean -0.400 % (fcc S_q 0 sigma. 1e5 V_dl (mean of 1)), worst trial -0.400 % (fcc S_q 0 sigma. 1e5 V_dl (a.csv))' out.txt ||
  fail "fcc's worst mean and trial"
# the mean of rdp's P-P differences: (-1.5 % + 1 %) / 2 = -0.25 %
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "rdp" && $c["method"] == "V_pp" { m = $c["mean_difference"]; exit !(m > -0.00251 && m < -0.00249) }' fit.csv ||
  fail "the mean difference of rdp V_pp is not -0.25 %"
# every answer there (a and d): the mean within 1 %, the worst trial not
"$build/fit-compare" --reference ref.csv --trials a.csv d.csv --out fit5 > out5.txt
grep -q 'worst mean +0.500 % (rdp S_q 5e-7 sigma. 1e5 V_dl (mean of 2)): within the 1 % limit; worst trial -1.500 % (rdp S_q 5e-7 sigma. 1e5 V_pp (a.csv)): NOT within it' out5.txt ||
  fail "the mean within the limit and the worst trial not"
# a state the reference has no answer for is named and left out, not held against the trials
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,500,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,300,,,2e4" > ref2.csv
"$build/fit-compare" --reference ref2.csv --trials a.csv --limit 0.02 --out fit6 > out6.txt
grep -q 'rdp S_q 5e-7 sigma. 1e5 V_dl: no reference value (left out)' out6.txt || fail "a missing reference value is not named"
grep -q '0 without an answer, 1 without a reference value; worst mean -1.500 %.*: within the 2 % limit' out6.txt ||
  fail "a missing reference value was held against the trial"
# within a 2 % limit only when every state has its answers: not here (b lacks fcc V_dl)
"$build/fit-compare" --reference ref.csv --trials a.csv b.csv --limit 0.02 --out fit2 | grep -q 'NOT within the 2 % limit' ||
  fail "a missing answer passed"
"$build/fit-compare" --reference ref.csv --trials a.csv --limit 0.02 --out fit3 | grep -q ': within the 2 % limit' ||
  fail "trial a alone is within 2 %"
# a trial lacking a state altogether is named
head -2 a.csv > c.csv
"$build/fit-compare" --reference ref.csv --trials c.csv --out fit4 | grep -q 'rdp S_q 5e-7 sigma. 1e5 V_pp: no answer in c.csv' ||
  fail "a missing state is not named"
# several references: rdp V_pp is referenced to the mean of 300 and 310 m/s (305, sample s.d.
# 7.0711 m/s = 2.318 %), so trial a's 295.5 is -3.115 %; fcc, absent from refb, keeps the first
# reference; refb's extra state (rlp) is not one of the first reference's and is not compared
printf '%s\n' "$header" "rdp,5e-7,1e5,0,0.57,6,310,,,2e4" "rlp,0,1e5,0,0.63,5,250,250,,1e4" > refb.csv
"$build/fit-compare" --reference ref.csv refb.csv --trials a.csv --limit 0.02 --out fit7 > out7.txt
cat out7.txt
grep -q "rdp S_q 5e-7 sigma. 1e5 V_pp: reference the mean of 2 realisations, 305 m/s (300..310, standard deviation 2.318 %)" out7.txt ||
  fail "the mean of two references and their spread"
grep -q 'worst trial -3.115 % (rdp S_q 5e-7 sigma. 1e5 V_pp (a.csv)): NOT within it' out7.txt ||
  fail "the trial against the mean of two references"
grep -q '2 reference realisations; 1 state-methods referenced to a mean of several' out7.txt || fail "the count of averaged references"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "fcc" && $c["method"] == "V_pp" { ok = ok + ($c["reference"] == 500 && $c["references"] == 1 && $c["reference_spread"] == "") }
  $c["packing"] == "rdp" && $c["method"] == "V_pp" { ok = ok + ($c["reference"] == 305 && $c["references"] == 2) }
  $c["packing"] == "rlp" { ok = -9 }
  END { exit !(ok == 2) }' fit7.csv || fail "fit7.csv's reference columns"
# a value the first reference lacks is taken from a later one (ref2 has no rdp V_dl; refc's 290)
printf '%s\n' "$header" "rdp,5e-7,1e5,0,0.57,6,300,290,,2e4" > refc.csv
"$build/fit-compare" --reference ref2.csv refc.csv --trials a.csv --limit 0.02 --out fit8 > out8.txt
grep -q '0 without an answer, 0 without a reference value; worst mean -1.500 %' out8.txt || fail "the later reference's answer"
awk -F, 'NR > 1 && $1 == "rdp" && $4 == "V_dl" { d = $8 } END { exit !(d > 0.00499 && d < 0.00501) }' fit8.csv ||
  fail "rdp V_dl against refc's 290 m/s is not +0.5 %"
# one file twice (here as a reference and a trial) is refused, by name
if "$build/fit-compare" --reference ref.csv refb.csv --trials ./refb.csv --out fit9 > out9.txt 2>&1; then fail "a repeated file was accepted"; fi
grep -q 'refb.csv is given twice' out9.txt || fail "the repeated file is not named"
# the standard error of a mean: rdp V_pp of a and b (-1.5 %, +1 %): sample s.d. 1.7678 %, over sqrt(2)
# 1.25 % (one reference: no error of its own)
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "rdp" && $c["method"] == "V_pp" { s = $c["trial_spread"]; e = $c["standard_error"]
    exit !(s > 0.017677 && s < 0.017679 && e > 0.012499 && e < 0.012501) }' fit.csv ||
  fail "the trial spread and standard error of rdp V_pp are not 1.7678 % and 1.25 %"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["packing"] == "fcc" && $c["method"] == "V_dl" { exit !($c["trial_spread"] == "" && $c["standard_error"] == "") }' fit.csv ||
  fail "a mean of one answer has a spread or a standard error"
# resolved and unresolved misses: rdp V_pp +2.0 % and +2.2 % (mean 2.1 %, standard error 0.1 %: past
# 1 % by 11 of them), fcc V_pp +0.5 % and +2.5 % (mean 1.5 %, standard error 1 %: by half of one)
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,502.5,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,306,290,,2e4" > e.csv
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,512.5,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,306.6,290,,2e4" > f.csv
"$build/fit-compare" --reference ref.csv --trials e.csv f.csv --out fit10 > out10.txt
grep -q "more than two standard errors: rdp S_q 5e-7 sigma. 1e5 V_pp +2.100 % +- 0.100 %$" out10.txt ||
  fail "the resolved miss"
grep -q "not resolved by these trials): fcc S_q 0 sigma. 1e5 V_pp +1.500 % +- 1.000 %$" out10.txt ||
  fail "the unresolved miss"
# against the mean of two references (300 and 310 m/s: 2.318 % over sqrt(2) = 1.639 %), +2.0 % and
# +2.2 % of 305 m/s (311.1 and 311.71): mean +2.1 %, standard error hypot(0.1, 1.639) % = 1.642 %
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,500,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,311.1,290,,2e4" > g.csv
printf '%s\n' "$header" "fcc,0,1e5,200,0.35,12,500,510,,1e5" "rdp,5e-7,1e5,0,0.57,6,311.71,290,,2e4" > h.csv
"$build/fit-compare" --reference ref.csv refb.csv --trials g.csv h.csv --out fit11 > out11.txt
grep -q "not resolved by these trials): rdp S_q 5e-7 sigma. 1e5 V_pp +2.100 % +- 1.642 %$" out11.txt ||
  fail "the reference's own error is not in the standard error"
grep -q "more than two standard errors: none$" out11.txt || fail "a miss within two standard errors called resolved"
grep -q "not resolved by these trials): rdp S_q 5e-7 sigma. 1e5 V_pp -3.115 % (one answer: no standard error)$" out7.txt ||
  fail "a miss of one answer"
# --packings: only rdp's states are compared, so b's missing fcc answer is not counted; an unknown
# packing is refused
"$build/fit-compare" --reference ref.csv --trials a.csv b.csv --packings rdp --out fit12 > out12.txt
grep -q '1 states of packings not asked for (--packings) left out' out12.txt || fail "the left-out states are not counted"
grep -q '0 without an answer, 0 without a reference value; worst mean +0.500 % (rdp' out12.txt || fail "--packings rdp"
! grep -q '^fcc' fit12.csv || fail "fit12.csv holds fcc rows"
if "$build/fit-compare" --reference ref.csv --trials a.csv --packings hcp --out fit13 > out13.txt 2>&1; then fail "--packings hcp accepted"; fi
grep -q 'hcp' out13.txt || fail "the unknown packing is not named"
echo "fit-compare: worst case, mean, missing answers and the verdict as constructed"
