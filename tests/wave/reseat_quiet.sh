#!/usr/bin/env bash
# reseat_quiet.sh BUILD STATE WORK: the re-seating of a random state on the wave's mesh walls (the paper's
# wave through the 500-sphere RDP state at 0.1 MPa). 0. By default it runs its whole 2 ms (4,000 steps of
# 5e-7 s), as its description records. 1. With --reseat-quiet 0.01 it ends at a check, below the planned
# most, with a kinetic energy left below 0.01 of the pulse's work. 2. A stricter criterion takes more
# steps and leaves less energy, and V_S,P-P moves by less than 0.2 % (measured: 0.08 % on this state; on
# paper-scale RDP states 1 % of the work and a 4 ms re-seating differ by at most 0.03 %, but a weakly
# received 2,000-sphere RLP wave picked a false arrival after it, docs/paper/runs.md, so it is not the
# default). 3. A criterion the time cap cannot reach stops at the cap with a warning that names the
# option, and the wave still runs.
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
exit $fail
