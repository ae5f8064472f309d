#!/usr/bin/env bash
# reseat_time.sh BUILD WORK STATE: wave.reseat_time sets the random states' damped re-seating before the
# pulse (here the 500-sphere RDP state at 0.1 MPa of preparation.rdp_small). The paper's study plans
# 2 ms, a copy with reseat_time = 1e-3 plans 1 ms: each wave's manifest names its time (so a wave made
# with the other is not reused) and wave-plan's re-seating steps halve (to one step) at the same
# step. A copy with reseat_damping_time = 1e-4 plans that tau (and the steps of half the critical step
# it allows): its manifest names it, the default's does not (the waves made before the key existed stay
# the same inputs), and study-plan refuses to take one wave for the other.
# reseat_relax_time adds the slow modes' relaxation before it (below). Planner only: no wave run. (Out of range: bad_study_files.sh.)
set -euo pipefail
build=$1; work=$2; state=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
status=0
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_time = 1e-3/' "$root/studies/paper.toml" > "$work/shorter.toml"
grep -q '^reseat_time = 1e-3' "$work/shorter.toml" || { echo "the edit of studies/paper.toml failed"; exit 1; }
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_damping_time = 1e-4/' "$root/studies/paper.toml" > "$work/milder.toml"
grep -q '^reseat_damping_time = 1e-4' "$work/milder.toml" || { echo "the edit of studies/paper.toml failed"; exit 1; }
"$build/critical-timestep" --state "$state" --csv "$work/critical.csv" > /dev/null
planned() { awk -v k="$2" '$1 == "variable" && $2 == k { print $4 }' "$1.plan.liggghts"; }
for study in "$root/studies/paper.toml" "$work/shorter.toml" "$work/milder.toml"; do
  out=$work/$(basename "$study" .toml)
  "$build/study-plan" wave --study "$study" --state "$state" --out "$out" > /dev/null
  "$build/wave-plan" --inputs "$out.inputs.toml" --critical "$work/critical.csv" --include "$out.plan.liggghts" > /dev/null
done
for pair in "paper 0.002" "shorter 0.001"; do
  set -- $pair
  if awk -v want="$2" '$1 == "reseat_time" { found = 1; ok = ($3 == want) } END { exit !(found && ok) }' "$work/$1.inputs.toml"; then
    echo "ok: $1's wave manifest has reseat_time = $2"
  else echo "$work/$1.inputs.toml: no reseat_time = $2"; status=1; fi
done
a=$(planned "$work/paper" reseat_steps); b=$(planned "$work/shorter" reseat_steps)
da=$(planned "$work/paper" reseat_dt); db=$(planned "$work/shorter" reseat_dt)
awk -v a="$a" -v b="$b" -v da="$da" -v db="$db" 'BEGIN { ok = a > 0 && da == db && (b >= a / 2 - 1 && b <= a / 2 + 1)
  printf "re-seating: %s steps of %s s at 2 ms, %s steps of %s s at 1 ms: %s\n", a, da, b, db, ok ? "ok" : "WRONG"; exit !ok }' || status=1
# the damping time: named by the milder study's manifest only, planned as tau, at the same step
tau_default=$(planned "$work/paper" reseat_tau); tau_milder=$(planned "$work/milder" reseat_tau)
dm=$(planned "$work/milder" reseat_dt); sm=$(planned "$work/milder" reseat_steps)
if ! grep -q reseat_damping_time "$work/paper.inputs.toml" && grep -q '^reseat_damping_time = 0.0001' "$work/milder.inputs.toml"; then
  echo "ok: only the milder study's wave manifest names reseat_damping_time (0.0001)"
else echo "reseat_damping_time: paper $(grep -c reseat_damping_time "$work/paper.inputs.toml") lines, milder: $(grep reseat_damping_time "$work/milder.inputs.toml")"; status=1; fi
awk -v a="$tau_default" -v b="$tau_milder" -v da="$da" -v dm="$dm" -v sa="$a" -v sm="$sm" 'BEGIN {
  ok = a == 2e-5 && b == 1e-4 && dm == da && sm == sa
  printf "damping time: tau %s s by default, %s s milder, at %s s steps (%s of them): %s\n", a, b, dm, sm, ok ? "ok" : "WRONG"; exit !ok }' || status=1
# a wave made with one tau (finished: its inputs become its manifest) is not taken for one with the other
"$build/study-plan" finish --result "$work/milder"
if "$build/study-plan" wave --study "$root/studies/paper.toml" --state "$state" --out "$work/milder" > "$work/refused.txt" 2>&1; then
  echo "the milder wave was taken for the paper's: $(cat "$work/refused.txt")"; status=1
elif grep -q reseat_damping_time "$work/refused.txt"; then echo "ok: the milder wave is refused for the paper's study, the difference named"
else echo "refused without naming reseat_damping_time: $(cat "$work/refused.txt")"; status=1; fi
# the slow modes' relaxation before the re-seating: none by default (study-plan get prints nothing), and
# a copy with reseat_relax_time = { rlp = 4e-3 } relaxes RLP only: the RDP wave plans none and its
# manifest is the paper's; one with reseat_relax_time = 4e-3 plans 4 ms at tau 1e-4 s in the
# re-seating's steps, and its manifest names both keys.
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_relax_time = { rlp = 4e-3 }/' "$root/studies/paper.toml" > "$work/relax_rlp.toml"
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_relax_time = 4e-3/' "$root/studies/paper.toml" > "$work/relaxed.toml"
for study in "$work/relax_rlp.toml" "$work/relaxed.toml"; do
  out=$work/$(basename "$study" .toml)
  "$build/study-plan" wave --study "$study" --state "$state" --out "$out" > /dev/null
  "$build/wave-plan" --inputs "$out.inputs.toml" --critical "$work/critical.csv" --include "$out.plan.liggghts" > /dev/null
done
got() { "$build/study-plan" get "$1" "$2"; }
if [ -z "$(got "$root/studies/paper.toml" wave.reseat_relax_time)" ] && [ "$(got "$work/relax_rlp.toml" wave.reseat_relax_time)" = "rlp 0.004" ] &&
   [ "$(got "$work/relaxed.toml" wave.reseat_relax_damping_time)" = "rdp 0.0001, rlp 0.0001" ]; then
  echo "ok: study-plan get names the relaxation of the packings that have one only"
else echo "study-plan get wave.reseat_relax_time: paper '$(got "$root/studies/paper.toml" wave.reseat_relax_time)', rlp only '$(got "$work/relax_rlp.toml" wave.reseat_relax_time)'"; status=1; fi
rr=$(planned "$work/relax_rlp" reseat_relax_steps); rs=$(planned "$work/relaxed" reseat_relax_steps)
rt=$(planned "$work/relaxed" reseat_relax_tau); rd=$(planned "$work/relaxed" reseat_dt)
if [ "$rr" = 0 ] && ! grep -q reseat_relax "$work/relax_rlp.inputs.toml" && grep -q '^reseat_relax_time = 0.004' "$work/relaxed.inputs.toml" &&
   grep -q '^reseat_relax_damping_time = 0.0001' "$work/relaxed.inputs.toml"; then
  echo "ok: the RDP wave of the RLP-only relaxation has none; the relaxed study's manifest names both keys"
else echo "relaxation: RLP-only plans $rr steps ($(grep -c reseat_relax "$work/relax_rlp.inputs.toml") manifest lines); relaxed: $(grep reseat_relax "$work/relaxed.inputs.toml" | tr '\n' ' ')"; status=1; fi
awk -v n="$rs" -v d="$rd" -v d0="$da" -v t="$rt" 'BEGIN { x = n * d; ok = d == d0 && t == 1e-4 && x >= 4e-3 && x < 4e-3 + d
  printf "relaxation: %s steps of %s s at tau %s s: %s\n", n, d, t, ok ? "ok" : "WRONG"; exit !ok }' || status=1
# wave.reseat_relax_transits = 8: the relaxation lasts eight transits L / V_estimate of the state (the
# plan's walls and analytic V), in the re-seating's steps; the manifest names the transits, not a time.
# Four transits of this short sample (0.78 ms) are fewer than ten damping times: wave-plan refuses them.
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_relax_transits = 4/' "$root/studies/paper.toml" > "$work/four.toml"
"$build/study-plan" wave --study "$work/four.toml" --state "$state" --out "$work/four" > /dev/null
"$root/tests/expect_error.sh" "four.inputs.toml: wave.reseat_relax_transits = 4 is 0.000782.* s at this state's V estimate .* m/s, less than ten of its damping times \(0.0001 s\): raise it" \
  "$build/wave-plan" --inputs "$work/four.inputs.toml" --critical "$work/critical.csv" --include "$work/four.plan.liggghts" > /dev/null \
  && echo "ok: four transits of this sample are refused by wave-plan, the key and the times named" || status=1
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_relax_transits = 8/' "$root/studies/paper.toml" > "$work/transits.toml"
"$build/study-plan" wave --study "$work/transits.toml" --state "$state" --out "$work/transits" > /dev/null
"$build/wave-plan" --inputs "$work/transits.inputs.toml" --critical "$work/critical.csv" --include "$work/transits.plan.liggghts" > /dev/null
tn=$(planned "$work/transits" reseat_relax_steps); td=$(planned "$work/transits" reseat_dt)
tv=$(planned "$work/transits" V_estimate); tb=$(planned "$work/transits" z_bottom); tt=$(planned "$work/transits" z_top)
if grep -q '^reseat_relax_transits = 8' "$work/transits.inputs.toml" && ! grep -q '^reseat_relax_time' "$work/transits.inputs.toml" &&
   [ "$(got "$work/transits.toml" wave.reseat_relax_transits)" = "rdp 8, rlp 8" ] && [ -z "$(got "$work/transits.toml" wave.reseat_relax_time)" ]; then
  echo "ok: the transits study's manifest and study-plan get name the transits, not a time"
else echo "transits: $(grep reseat_relax "$work/transits.inputs.toml" | tr '\n' ' '), get '$(got "$work/transits.toml" wave.reseat_relax_transits)'"; status=1; fi
awk -v n="$tn" -v d="$td" -v v="$tv" -v b="$tb" -v t="$tt" 'BEGIN { want = 8 * (t - b) / v; x = n * d; ok = n > 0 && x >= want && x < want + d
  printf "relaxation in transits: %s steps of %s s = %.4g s for 8 L / V = %.4g s (L %.4g m, V %s m/s): %s\n", n, d, x, want, t - b, v, ok ? "ok" : "WRONG"; exit !ok }' || status=1
# wave.reseat_step = "wave": the re-seating in the wave's own step (0.7 of the critical step for the
# paper's random waves), at most tau / 20 = 1e-6 s, at least half the critical step; the manifest names it
sed -E 's/^(vtk_interval = .*)$/\1\nreseat_step = "wave"/' "$root/studies/paper.toml" > "$work/wave_step.toml"
"$build/study-plan" wave --study "$work/wave_step.toml" --state "$state" --out "$work/wave_step" > /dev/null
"$build/wave-plan" --inputs "$work/wave_step.inputs.toml" --critical "$work/critical.csv" --include "$work/wave_step.plan.liggghts" > /dev/null
dw=$(planned "$work/wave_step" reseat_dt); dtw=$(planned "$work/wave_step" dt); sw=$(planned "$work/wave_step" reseat_steps)
crit=$("$root/tests/csv_value.sh" "$work/critical.csv" dt_critical)
grep -q "^reseat_step = 'wave'" "$work/wave_step.inputs.toml" || { echo "no reseat_step = 'wave' in $work/wave_step.inputs.toml"; status=1; }
awk -v d="$dw" -v w="$dtw" -v c="$crit" -v s="$sw" -v d0="$da" -v s0="$a" 'BEGIN { e = w; if (e < c / 2) e = c / 2; if (e > 1e-6) e = 1e-6
  ok = d > 0.995 * e && d < 1.005 * e && d >= d0 && s <= s0
  printf "reseat_step wave: %s steps of %s s (wave step %s s, critical %s s; half_critical: %s of %s s): %s\n", s, d, w, c, s0, d0, ok ? "ok" : "WRONG"; exit !ok }' || status=1
exit $status
