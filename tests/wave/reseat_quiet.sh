#!/usr/bin/env bash
# reseat_quiet.sh BUILD STATE WORK: the re-seating of a random state on the wave's mesh walls (the paper's
# wave through the 500-sphere RDP state at 0.1 MPa). 0. By default it runs its whole 2 ms in steps of half
# the state's critical step (at most tau / 20 = 1e-6 s), as its description records, and its manifest
# says so (reseat_step); --reseat-step damping takes the first rule's steps (tau / 40 = 5e-7 s, at most
# a third of the critical step), its manifest without the key (as the waves made before it), V_S,P-P
# within 0.05 % of the default's (paper scale: 0.01 %, docs/paper/runs.md); a finished wave is not
# taken for one with the other step, and an unknown rule is refused by name. 1. With --reseat-quiet 0.01 it ends at a check, below the planned
# most, with a kinetic energy left below 0.01 of the pulse's work. 2. A stricter criterion takes more
# steps and leaves less energy, and V_S,P-P moves by less than 0.2 % (measured: 0.08 % on this state; on
# paper-scale RDP states 1 % of the work and a 4 ms re-seating differ by at most 0.03 %, but a weakly
# received 2,000-sphere RLP wave picked a false arrival after it, docs/paper/runs.md, so it is not the
# default). 3. A criterion the time cap cannot reach stops at the cap with a warning that names the
# option, and the wave still runs. 4. A relaxation of the slow modes before it (below).
set -euo pipefail
build=$1; state=$2; work=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
source "$root/scripts/lib.sh"
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
fail=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }
key() { awk -v k="$2" '$1 == k { print $2; found = 1 } END { exit !found }' "$1"; }   # a value by its name
plan() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4; found = 1 } END { exit !found }' "$1"; }

bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --out "$work/fixed" > /dev/null
f=$work/fixed
steps0=$(key "$f.wave.txt" reseat_steps_run); planned=$(plan "$f.plan.liggghts" reseat_steps); dt0=$(plan "$f.plan.liggghts" reseat_dt)
echo "default: $steps0 damped steps of $dt0 s, $planned planned"
awk -v s="$steps0" -v p="$planned" -v d="$dt0" 'BEGIN { t = s * d; exit !(s == p && t > 1.999e-3 && t < 2.001e-3) }' \
  && ok "by default the re-seating runs its whole 2 ms" || bad "default re-seating: $steps0 steps of $dt0 s, $planned planned"
dt_crit=$("$root/tests/csv_value.sh" "$f.critical.csv" dt_critical)
awk -v d="$dt0" -v c="$dt_crit" 'BEGIN { h = c / 2; if (h > 1e-6) h = 1e-6; exit !(d > 0.995 * h && d < 1.005 * h) }' \
  && ok "the default step is half the critical step $dt_crit s (three digits)" || bad "re-seating step $dt0 s, critical $dt_crit s"
grep -q "^reseat_step = 'half_critical'" "$f.manifest.toml" && ok "the manifest records the re-seating's step" \
  || bad "no reseat_step in $f.manifest.toml"

bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-step damping --out "$work/damping" > /dev/null
g=$work/damping
dt1=$(plan "$g.plan.liggghts" reseat_dt); steps1=$(key "$g.wave.txt" reseat_steps_run)
awk -v d="$dt1" -v c="$dt_crit" 'BEGIN { h = c / 3; if (h > 5e-7) h = 5e-7; exit !(d > 0.995 * h && d < 1.005 * h) }' \
  && ok "--reseat-step damping: $steps1 steps of $dt1 s (tau / 40, at most dt_crit / 3)" || bad "damping rule: step $dt1 s, critical $dt_crit s"
! grep -q '^reseat_step' "$g.manifest.toml" && ok "its manifest has no reseat_step, as the waves made before it" \
  || bad "$g.manifest.toml records a reseat_step"
va=$("$here/velocity_of.sh" "$f.velocity.csv" p-p); vb=$("$here/velocity_of.sh" "$g.velocity.csv" p-p)
awk -v a="$va" -v b="$vb" 'BEGIN { d = a / b - 1; exit !(d < 5e-4 && d > -5e-4) }' \
  && ok "V_S,P-P $va m/s within 0.05 % of the first rule's $vb" || bad "V_S,P-P $va against $vb m/s"
out=$(bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --out "$g" 2>&1) && bad "a wave with the other step was taken: $out" \
  || { grep -q "reseat_step" <<<"$out" && ok "the damping wave is not taken for the default one (the difference named)" || bad "refusal without reseat_step: $out"; }
"$root/tests/expect_error.sh" "reseat-step must be half_critical, damping or wave, got 'fast'" \
  bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-step fast --out "$work/fast" > /dev/null \
  && ok "an unknown --reseat-step is refused by name" || bad "--reseat-step fast was not refused"

bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-quiet 0.01 --reseat-max-time 6e-3 --out "$work/quiet" > /dev/null
d=$work/quiet
steps=$(key "$d.wave.txt" reseat_steps_run); left=$(key "$d.wave.txt" reseat_ke_left); W=$(key "$d.wave.txt" pulse_work)
most=$(plan "$d.plan.liggghts" reseat_steps); check=$(plan "$d.plan.liggghts" reseat_check_steps)
quiet=$(awk -F' = ' '$1 == "reseat_quiet" { print $2 }' "$d.manifest.toml")
echo "quiet 0.01: $steps damped steps (checks of $check, at most $most), kinetic energy left $left J, pulse work $W J, quiet $quiet"
awk -v s="$steps" -v c="$check" -v m="$most" 'BEGIN { exit !(s > 0 && s < m && s % c == 0) }' \
  && ok "the re-seating ended at a check before its cap" || bad "re-seating steps $steps (checks of $check, at most $most)"
awk -v l="$left" -v w="$W" -v q="$quiet" 'BEGIN { exit !(q > 0 && l < q * w) }' \
  && ok "the energy left is below $quiet of the pulse work" || bad "energy left $left J, pulse work $W J, quiet $quiet"

bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-quiet 1e-4 --reseat-max-time 6e-3 --out "$work/strict" > /dev/null
s=$work/strict
steps2=$(key "$s.wave.txt" reseat_steps_run); left2=$(key "$s.wave.txt" reseat_ke_left)
v1=$("$here/velocity_of.sh" "$d.velocity.csv" p-p); v2=$("$here/velocity_of.sh" "$s.velocity.csv" p-p)
echo "1e-4 of the work: $steps2 steps, $left2 J left; V_S,P-P $v2 against $v1 m/s"
awk -v a="$steps" -v b="$steps2" -v la="$left" -v lb="$left2" 'BEGIN { exit !(b > a && lb < la) }' \
  && ok "a stricter criterion takes more steps and leaves less energy" || bad "stricter criterion: $steps2 steps, $left2 J"
awk -v a="$v1" -v b="$v2" 'BEGIN { d = b / a - 1; exit !(d < 2e-3 && d > -2e-3) }' \
  && ok "V_S,P-P within 0.2 % of the stricter re-seating's" || bad "V_S,P-P $v1 against $v2 m/s"

bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-quiet 1e-9 --reseat-max-time 2e-4 --out "$work/capped" > /dev/null
c=$work/capped
steps3=$(key "$c.wave.txt" reseat_steps_run); most3=$(plan "$c.plan.liggghts" reseat_steps)
echo "capped at 2e-4 s: $steps3 steps of at most $most3"
awk -v s="$steps3" -v m="$most3" 'BEGIN { exit !(s >= m) }' && ok "the re-seating stopped at its cap" || bad "capped run: $steps3 of $most3 steps"
grep -q "WARNING: the re-seating left .*(raise --reseat-max-time)" "$c.log" && ok "the log warns and names --reseat-max-time" \
  || bad "no warning in $c.log"
[ -s "$c.velocity.csv" ] && ok "the wave ran after the capped re-seating" || bad "no velocities of the capped run"

# 4. --reseat-relax-time first relaxes the slow modes at the milder damping time (1e-4 s by default) in
# the same steps, then the re-seating runs its whole 2 ms: the description records the relaxation's
# steps, the log names it, the manifest both keys, and V_S,P-P stays within 0.5 % of the default's.
bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --reseat-relax-time 1e-3 --out "$work/relaxed" > /dev/null
r=$work/relaxed
relax=$(key "$r.wave.txt" reseat_relax_steps); planned_r=$(plan "$r.plan.liggghts" reseat_relax_steps)
dt_r=$(plan "$r.plan.liggghts" reseat_dt); tau_r=$(plan "$r.plan.liggghts" reseat_relax_tau); steps4=$(key "$r.wave.txt" reseat_steps_run)
echo "relaxed: $relax steps of $dt_r s at tau $tau_r s, then $steps4 damped steps"
awk -v n="$relax" -v p="$planned_r" -v d="$dt_r" -v d0="$dt0" -v t="$tau_r" -v s="$steps4" -v s0="$steps0" \
  'BEGIN { x = n * d; exit !(n == p && d == d0 && t == 1e-4 && x > 0.999e-3 && x < 1.001e-3 + d && s == s0) }' \
  && ok "the relaxation ran 1 ms at tau 1e-4 s in the re-seating's steps, then the whole re-seating" \
  || bad "relaxation: $relax steps (planned $planned_r) of $dt_r s at $tau_r s, then $steps4 (default $steps0)"
grep -q "wave: relaxing the slow modes of .* $planned_r steps of" "$r.log" && ok "the log names the relaxation" \
  || bad "no relaxation line in $r.log"
grep -q '^reseat_relax_time = 0.001' "$r.manifest.toml" && grep -q '^reseat_relax_damping_time = 0.0001' "$r.manifest.toml" \
  && ! grep -q reseat_relax "$f.manifest.toml" && ok "only the relaxed wave's manifest names the relaxation" \
  || bad "manifests: $(grep reseat_relax "$r.manifest.toml" "$f.manifest.toml" | tr '\n' ' ')"
[ "$(key "$f.wave.txt" reseat_relax_steps)" = 0 ] && ok "the default wave records no relaxation" || bad "the default wave records a relaxation"
vr=$("$here/velocity_of.sh" "$r.velocity.csv" p-p)
awk -v a="$va" -v b="$vr" 'BEGIN { d = b / a - 1; exit !(d < 5e-3 && d > -5e-3) }' \
  && ok "V_S,P-P $vr m/s within 0.5 % of the default's $va" || bad "V_S,P-P $vr against $va m/s"
out=$(bash "$root/scripts/wave.sh" --state "$state" --vtk-dt 0 --out "$r" 2>&1) && bad "the relaxed wave was taken for the default one: $out" \
  || { grep -q "reseat_relax" <<<"$out" && ok "the relaxed wave is not taken for the default one (the difference named)" || bad "refusal without reseat_relax: $out"; }
exit $fail
