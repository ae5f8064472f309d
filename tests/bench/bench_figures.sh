#!/usr/bin/env bash
# bench_figures.sh BUILD WORK: bench-figures on made-up logs, clocks and records whose figures are
# known by construction: medians of odd and even repeats, ratios to the first (stock) model and to
# one rank, rates and extrapolations, a stage table's split over the runs that print one; and the
# errors that name the file and line (a run without its loop line, a loop line that does not parse,
# a clock that ends before it starts).
set -euo pipefail
build=$1; work=$2
here=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $1"; exit 1; }
loop() { echo "Loop time of $1 on $2 procs for $3 steps with $4 atoms, finish time Wed Dec 23 19:01:58 2026"; }

# contact-cost: stock 1.0, 1.2, 1.1 s (median 1.1), rough 1.3, 1.0, 1.2 s (median 1.2): ratio 1.091;
# 3,200 atoms x 2,000 steps / 1.1 s = 5.818e6 particle-steps/s
{ echo "LIGGGHTS (Version x)"; loop 0.01 1 0 3200   # a set-up run before the first BENCHMARK: not counted
  for t in "1.0 1.3" "1.2 1.0" "1.1 1.2"; do set -- $t
    echo 'print "BENCHMARK model=${normal}+${tangential} S_q=${S_q} repeat=${rep}"'
    echo "BENCHMARK model=hertz+history S_q=0 repeat=1"; loop "$1" 1 2000 3200
    echo "BENCHMARK model=rough+rough S_q=1e-6 repeat=1"; echo "Step Time"; loop "$2" 1 2000 3200
  done; } > cost.log
"$build/bench-figures" contact-cost --log cost.log > cost.txt; cat cost.txt
grep -Eq '^hertz\+history S_q=0 +1\.1000 +5\.818e\+06 +1\.000 +3$' cost.txt || fail "the stock model's median, rate or ratio"
grep -Eq '^rough\+rough S_q=1e-6 +1\.2000 +5\.333e\+06 +1\.091 +3$' cost.txt || fail "the rough model's median, rate or ratio"
head -n -1 cost.log > cut.log
"$here/expect_error.sh" 'cut.log:[0-9]+: the run of .rough\+rough S_q=1e-6. has no loop line' "$build/bench-figures" contact-cost --log cut.log
sed 's/^Loop time of 1.3 /Loop time of 1.3x /' cost.log > bad.log
"$here/expect_error.sh" "bad.log:[0-9]+: '1.3x' after 'Loop time of ' is not a number" "$build/bench-figures" contact-cost --log bad.log
"$here/expect_error.sh" 'no BENCHMARK line' "$build/bench-figures" contact-cost --log "$here/bench/bench_figures.sh"

# scaling, two repeats (even: the median is the mean of the two): 1 rank loops 10 + (2 + 2) and 14 s
# (median 14), 2 ranks 7 and 8 s (7.5): speed-up 1.87; wall 20, 22 and 10, 12 s: 21 / 11 = 1.91
mkdir scaling
write_run() {  # NAME LOOPS... (one loop line each) ; wall time from the clock
  local name=$1 wall=$2; shift 2
  for t in "$@"; do loop "$t" 1 100 3; done > "scaling/$name.log"
  printf 'start 1000.5\nend %s\n' "$wall" > "scaling/$name.clock"
}
write_run np1_1 1020.5 10 2 2; write_run np1_2 1022.5 14; write_run np2_1 1010.5 7; write_run np2_2 1012.5 8
for np in 1 2; do
  printf '%s\n' method,V_m_per_s,time_s,distance_m,status,detail "p-p,30$np.5,1e-3,0.3,ok,x" > "scaling/np${np}_1.velocity.csv"
done
printf '%s\n' "ITEM: TIMESTEP" 0 "ITEM: NUMBER OF ATOMS" 3 "ITEM: BOX BOUNDS pp pp ff" "0 1" "0 1" "0 1" \
  "ITEM: ATOMS id type x y z" "1 1 0.1 0.1 0.1" "2 1 0.5 0.5 0.5" "3 1 0.9 0.9 0.9" > state.atoms.dump
"$build/bench-figures" scaling --dir scaling --repeats 2 --state state > scaling.txt; cat scaling.txt
grep -q '^3 spheres, 2 repeats: loop time median 1 rank 14 s, 2 ranks 7.5 s: speed-up 1.87$' scaling.txt || fail "the loop medians or speed-up"
grep -q '1 rank 21 s, 2 ranks 11 s: speed-up 1.91$' scaling.txt || fail "the wall medians or speed-up"
grep -q 'V_S,P-P 1 rank 301.5, 2 ranks 302.5 m/s' scaling.txt || fail "V_S,P-P of the runs"
printf 'start 1000.5\nend 999\n' > scaling/np2_2.clock
"$here/expect_error.sh" "np2_2.clock: 'end' is before 'start'" "$build/bench-figures" scaling --dir scaling --repeats 2 --state state
"$here/expect_error.sh" "np1_3.log: cannot read" "$build/bench-figures" scaling --dir scaling --repeats 3 --state state

# fine-run and fcc-cost: two waves of 1e-3 s at 4e-7 and 5e-7 s (2,500 and 2,000 steps, 1e6 each at
# 1e-9 s); the rate run 20,000 steps in 4 s = 5,000 steps/s, so 2e6 / 5000 = 400 s of loops; the
# default study 40 s of wall, its waves 1.5 + 2.5 s of loops: 10 x and 100 x
[ "$("$build/bench-figures" fine-run --measure 20000 --fine-dt 1e-9)" = 2e-05 ] || fail "fine-run's end time"
mkdir -p fcc/study/waves
for w in "a 4e-7 1.5" "b 5e-7 2.5"; do set -- $w
  printf 'dt %s\nt_end 1e-3\n' "$2" > "fcc/study/waves/$1.wave.txt"; loop "$3" 2 100 3200 > "fcc/study/waves/$1.log"
  cp "fcc/study/waves/$1.log" "fcc/study/waves/$1.log.screen"   # the screen copy is not a second wave
done
loop 4 1 20000 3200 > fcc/rate.log
printf 'start 100\nend 140\n' > fcc/study.clock
"$build/bench-figures" fcc-cost --dir fcc > fcc.txt; cat fcc.txt
grep -q '^paper-scale FCC study, 2 waves: default step 40.0 s wall (LIGGGHTS loops 4.0 s' fcc.txt || fail "the default study's figures"
grep -q '^at 1e-09 s: 5000.0 steps/s measured over 20000 steps -> 400 s of LIGGGHTS loops extrapolated$' fcc.txt || fail "the rate or the extrapolation"
grep -q '^ratio 1e-09 s / default: 10 x (wall of the whole default study), 100 x (loops only)$' fcc.txt || fail "the ratios"
grep -q '^b,5e-07,2000,1000000$' fcc/extrapolation.csv || fail "the extrapolation table"

# path-cost: a stage of two runs (3 + 1 s, 300 + 100 steps, 4 servo updates); the split printed for the
# 3 s run only (Pair 2.4 s: 80 % of the loops that print one); 10 spheres x 400 steps / 4 s = 1000
{ echo "servo update 1: sigma_xx 0"; echo "servo update 4: sigma_xx 1000"; loop 3 2 300 10
  echo "Pair  time (%) = 2.4 (80)"; echo "Neigh time (%) = 0.3 (10)"; echo "Comm  time (%) = 0.15 (5)"; loop 1 2 100 10; } > stage1.log
echo "    stage took 12 s; elapsed 12 s; 0 stage(s) to go" > prepare.txt
printf 'start 0\nend 15.2\n' > path.clock
"$build/bench-figures" path-cost --logs stage1.log --spheres 10 --prepare-txt prepare.txt --clock path.clock > path.txt; cat path.txt
grep -Eq '^stage1 +4 +400 +4.0 +80.0 +10.0 +5.0 +1000$' path.txt || fail "the stage's row"
grep -q '^LIGGGHTS loop time of the path: 4 s = 0.00 h$' path.txt || fail "the path's loop time"
grep -q '^wall time of the stages run here (scripts included): 12 s = 0.00 h over 1 stages$' path.txt || fail "the stages' wall time"
grep -q '^wall 15 s this invocation$' path.txt || fail "the invocation's wall time"
echo "servo update x1: sigma_xx 0" > stage2.log
"$here/expect_error.sh" "stage2.log:1: 'x1' is not a servo update number" "$build/bench-figures" path-cost --logs stage2.log --spheres 10
# sweep-row: two runs in the log (100 + 50 steps of 50 atoms: 7,500 particle-steps, 2 + 1 s of loops),
# the largest KinEng of the thermo rows 5e-9 J (a printed line between them is not a row), 1e-6 s
# against a critical 2e-6 s, P-P answered and dL/dt not, the signal's and the energy's figures as
# the tools word them
{ echo "Step Time KinEng CPU"; echo "0 0 1e-9 0"; echo "print 1 9e-3 2"; echo "10 1e-6 3e-9 0"; loop 2 1 100 50
  echo "wave: x-pulse 55 steps"; echo "    Step Time KinEng CPU"; echo "100 2e-6 5e-9 0"; loop 1 1 50 50; } > dt1e-6.log
printf 'start 1\nend 3\n' > dt1e-6.clock
printf '%s\n' method,V_m_per_s,time_s,distance_m,status,detail "p-p,300,1e-3,0.3,ok,x" "dl-dt,,,,no answer,R^2 low" > dt1e-6.velocity.csv
printf '%s\n' state,dt_critical s,2e-6 > critical.csv
echo "receiver stress: RMS difference 0.2731 %, largest 1.234 % of the reference peak (10 records to t = 1 s)" > signal.txt
echo "balance (kinetic + elastic - work): largest 0.0335 % of W_in (t = 1 s), at the end 0.01 %" > energy.txt
row=$("$build/bench-figures" sweep-row --run dt1e-6 --dt 1e-6 --critical critical.csv --signal signal.txt --energy energy.txt)
echo "$row"
[ "$row" = "1e-6,0.5,2.00,7500,300,,5e-09,ok,3.00,0.2731,1.234,0.0335" ] || fail "the sweep row"
row=$("$build/bench-figures" sweep-row --run dt1e-6 --dt 1e-6 --critical critical.csv --status unstable --signal none.txt --energy none.txt)
[ "$row" = "1e-6,0.5,2.00,7500,300,,5e-09,unstable,3.00,,," ] || fail "a row without signal or energy: $row"
"$here/expect_error.sh" "--dt: '1e-6s' is not a positive time step" "$build/bench-figures" sweep-row --run dt1e-6 --dt 1e-6s --critical critical.csv
# sweep-table: differences from the first row, empty where a value is missing
printf '%s\n' dt,V_pp,V_dl,energy_balance_percent 1e-9,300,290,2.8 1e-6,303,,2.9 > sweep.raw
"$build/bench-figures" sweep-table --raw sweep.raw --out sweep.csv; cat sweep.csv
[ "$(sed -n 2p sweep.csv)" = "1e-9,300,290,2.8,0,0,0" ] && [ "$(sed -n 3p sweep.csv)" = "1e-6,303,,2.9,1,,0.1" ] || fail "the sweep table's differences"
# length-table: each length against the 200-layer row of its S_q and sigma; no answer stays empty
printf '%s\n' S_q,sigma,layers,V_pp,V_dl 0,1e5,200,500,400 0,1e5,40,490,404 0,1e6,200,800,800 0,1e6,40,,808 > length.raw
"$build/bench-figures" length-table --raw length.raw --out length.csv; cat length.csv
[ "$(sed -n 2p length.csv)" = "0,1e5,40,490,404,-2.000,1.000" ] && [ "$(sed -n 3p length.csv)" = "0,1e6,40,,808,,1.000" ] ||
  fail "the length table"
printf '%s\n' S_q,sigma,layers,V_pp,V_dl 0,1e5,40,490,404 > noref.raw
"$here/expect_error.sh" "noref.raw: no row of 200 layers for S_q 0, sigma 1e5" "$build/bench-figures" length-table --raw noref.raw --out x.csv
# random-sample: 0.62 W^2 L / (pi / 6): the preset's 143 x 6 D RDP (6,096) and 143 x 7 D RLP (8,297)
[ "$("$build/bench-figures" random-sample --length 143 --width 6)" = 6096 ] &&
  [ "$("$build/bench-figures" random-sample --length 143 --width 7)" = 8297 ] &&
  [ "$("$build/bench-figures" random-sample --length 143 --width 7 --print aspect)" = 20.4286 ] || fail "a random sample's size"
# size-summary: size 40x6 V_pp 300 and 306 (mean 303, sd 4.243, se 3), dL/dt one answer 290 (se 0);
# size 20x6 V_pp 297.5 (one realisation): -1.82 % of 303 with se 100 * 297.5 * 3 / 303^2 = 0.97 %
printf '%s\n' L_over_D,W_over_D,seed,n,e,C_N_no_rattlers,V_pp,V_dl,V_xcorr 40,6,1,1705,0.57,6,300,290, 40,6,2,1705,0.57,6,306,, \
  20,6,1,853,0.58,6,297.5,, > runs.csv
"$build/bench-figures" size-summary --runs runs.csv --out sizes.csv; cat sizes.csv
[ "$(sed -n 2p sizes.csv)" = "40,6,1705,2,303.00,3.00,290.00,0.00,0,,0," ] && [ "$(sed -n 3p sizes.csv)" = "20,6,853,1,297.50,0.00,,,-1.82,0.97,," ] ||
  fail "the size summary"
echo "bench-figures: every figure as constructed"
