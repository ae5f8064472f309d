#!/usr/bin/env bash
# Prepares a random packing path (paper: RDP or RLP): a cloud compressed to 1 kPa (RDP with mu = 0, RLP
# with mu = 0.15), then mu = 0.15 and further isotropic compression, saving an equilibrium state at each
# sigma'. Each stage is one LIGGGHTS run (decks/prepare_random.liggghts) from the previous saved state,
# checked by packing-state before the next starts. Finished stages are kept: rerunning resumes after the
# last saved state, and a resumed path gives the same states as an uninterrupted one (each stage always
# starts from the saved restart file).
#   scripts/prepare-random.sh --packing rdp|rlp [--n 35201] [--S_q 0] [--sigma "1e5 2e5 3e5 5e5 1e6 1e7"]
#                             [--out DIR] [--np 1] [--seed 15485863] [--aspect 10]
# --aspect is the cloud's length over its width (paper: about 10); the width is periodic.
# For RDP the frictionless cloud is first taken to 1 kPa within 3 % without an equilibrium requirement
# (state ${packing}_sigma1e3_frictionless); mu is then raised and the 1 kPa state made static.
# The 1 kPa state starts the path but is not one of the paper's states: the servo holds it to the same
# 0.8 % and net-contact-force ratio 2e-4 as the others, but it must only stay within 3 % without damping
# (frictionless packings at 1 kPa are barely jammed). Every later state must stay within 1 %.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
packing=""; n=35201; S_q=0; stresses="1e5 2e5 3e5 5e5 1e6 1e7"; out=""; np=1; seed=15485863; aspect=10
while [ $# -gt 0 ]; do
  case $1 in
    --packing) packing=$2 ;; --n) n=$2 ;; --S_q) S_q=$2 ;; --sigma) stresses=$2 ;; --out) out=$2 ;;
    --np) np=$2 ;; --seed) seed=$2 ;; --aspect) aspect=$2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
case $packing in
  rdp) mu_first=0 ;;
  rlp) mu_first=0.15 ;;
  *) die "--packing must be rdp or rlp, got '$packing'" ;;
esac
[[ $n =~ ^[0-9]+$ ]] && [ "$n" -ge 10 ] || die "--n must be an integer >= 10, got '$n'"
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
# LIGGGHTS aborts without a message on a seed that is not a prime above 10000, or that another fix of the
# deck already uses (decks/random_cloud.liggghts: the sphere template and the size distribution).
[[ $seed =~ ^[0-9]+$ ]] && awk -v n="$seed" 'BEGIN { if (n <= 10000) exit 1; for (p = 2; p * p <= n; p++) if (n % p == 0) exit 1 }' ||
  die "--seed must be a prime above 10000 (LIGGGHTS' requirement), got '$seed'"
taken=$(grep -oE '(particletemplate/sphere|particledistribution/discrete) [0-9]+' "$DECKS/random_cloud.liggghts" | awk '{ print $2 }')
for t in $taken; do
  [ "$seed" != "$t" ] || die "--seed $seed is used by the deck's sphere template or size distribution ($DECKS/random_cloud.liggghts); choose another prime"
done
is_number "$S_q" || die "--S_q: '$S_q' is not a number"
is_number "$aspect" && awk -v a="$aspect" 'BEGIN { exit !(a >= 0.5 && a <= 100) }' || die "--aspect must be a number in [0.5, 100], got '$aspect'"
previous=1e3
for s in $stresses; do
  is_number "$s" || die "--sigma: '$s' is not a number"
  awk -v a="$s" -v b="$previous" 'BEGIN { exit !(a > b) }' || die "--sigma: stresses must rise from 1e3 Pa, got $s after $previous"
  previous=$s
done
out=${out:-${packing}_Sq${S_q}_n${n}}
mkdir -p "$out"

D=2.54e-3; rho=2230
# Relaxation steps per servo update: about 1.2 transits of a shear wave through the sample. Length at
# aspect ratio a and solid fraction 0.62: L/D = (a^2 n (pi/6) / 0.62)^(1/3); with the step below
# (dt = 0.15 sqrt(m / k_N(10 N))) and V_S about 0.5 D sqrt(k_N(N) / m) (measured on the random packings)
# a transit takes (2 / 0.15) 10^(1/6) L/D = 19.6 L/D steps for Hertzian contacts. At least 1,300 steps.
L_over_D=$(awk -v n="$n" -v a="$aspect" 'BEGIN { printf "%.4g", (a * a * n * 3.141592653589793 / 6 / 0.62)^(1/3) }')
chunk=$(awk -v l="$L_over_D" 'BEGIN { c = 23.5 * l; printf "%d", (c > 1300 ? c : 1300) }')
# Servo and time step from the law (rough-law overlap): delta_target at N = sigma' D^2, and
# dt = 0.15 sqrt(m / k_N) with k_N at a high contact force 10 sigma' D^2. Margin: critical-timestep on
# the 2,000-sphere RLP state at 1 kPa gives 3.2e-6 s, 0.62 of that with the preparation's contact damping
# ratio 0.5 (velocity Verlet: 2 (sqrt(1 + z^2) - z) / omega), against dt = 8.3e-7 s here; a stress
# overshoot stiffens the contacts, and the margin lasts up to about 60 times the target stress.
stage_numbers() {
  local sigma=$1
  local N=$(awk -v s="$sigma" -v d=$D 'BEGIN { printf "%.10g", s * d * d }')
  local N_high=$(awk -v s="$sigma" -v d=$D 'BEGIN { printf "%.10g", 10 * s * d * d }')
  delta_target=$("$BUILD/rough-law" overlap --S_q "$S_q" --N "$N" | awk '{ print $1 }')
  local k=$("$BUILD/rough-law" overlap --S_q "$S_q" --N "$N_high" | awk '{ print $2 }')
  dt=$(awk -v k="$k" -v d=$D -v r=$rho 'BEGIN { m = r * 3.141592653589793 * d^3 / 6; printf "%.3g", 0.15 * sqrt(m / k) }')
  [ -n "$delta_target" ] && [ -n "$dt" ] || die "rough-law could not evaluate the law for S_q=$S_q sigma'=$sigma"
}

# Progress within a stage: the servo's latest progress line (every 10 updates) from LIGGGHTS' screen
# output, shown every 30 s when it changed.
watch_servo() {
  local screen=$1 last=""
  while sleep 30 < /dev/null > /dev/null 2>&1; do  # (sleep holds no pipe of the caller when killed)
    local line; line=$(grep "^servo update" "$screen" 2>/dev/null | tail -1 | cut -c1-170 || true)
    [ -n "$line" ] && [ "$line" != "$last" ] && echo "    ... $line" && last=$line
  done
}
watcher=""
trap '[ -n "$watcher" ] && kill "$watcher" 2>/dev/null' EXIT

# RDP: the frictionless cloud is first brought to 1 kPa without being held to equilibrium (barely jammed
# frictionless packings keep creeping), then mu is raised to 0.15 and the 1 kPa state is made static.
stages=("1e3" $stresses)
[ "$packing" = rdp ] && stages=("1e3_frictionless" "1e3" $stresses)
total=${#stages[@]}
started=$(date +%s); done_here=0
restart_in=none; z_top=0
for i in "${!stages[@]}"; do
  name=${stages[$i]}
  sigma=${name%_frictionless}
  state="$out/${packing}_sigma${name}"
  if [ -f "$state.summary.csv" ] && [ -f "$state.restart" ]; then
    echo "[$((i + 1))/$total] kept $state"
  else
    if [ "$i" -eq 0 ]; then start=random_cloud; mu=$mu_first; else start=random_resume; mu=0.15; fi
    frictionless=0; [ "$name" != "$sigma" ] && frictionless=1
    stage_numbers "$sigma"
    echo "[$((i + 1))/$total] $packing sigma' = $sigma Pa (mu = $mu, dt = $dt s, $chunk steps per servo update, $n spheres, $np rank(s)) ..."
    t0=$(date +%s)
    if [ "$frictionless" = 1 ]; then limits=(-var tolerance 0.03 -var max_unbalanced 5e-2 -var max_ke_ratio 1e300 -var settle_tolerance 1); check=()
    elif [ "$sigma" = 1e3 ]; then limits=(-var tolerance 0.008 -var settle_tolerance 0.03); check=(--tolerance 0.03 --max-unbalanced 1e-3)
    else limits=(-var tolerance 0.008 -var settle_tolerance 0.01); check=(--tolerance 0.01 --max-unbalanced 1e-3); fi
    watch_servo "$state.log.screen" & watcher=$!
    run_liggghts "$np" "$state.log" "$DECKS/prepare_random.liggghts" "${limits[@]}" -var start "$start" -var restart_in "$restart_in" \
      -var z_top_start "$z_top" -var n_particles "$n" -var chunk "$chunk" -var S_q "$S_q" -var mu "$mu" -var sigma "$sigma" -var dt "$dt" \
      -var delta_target "$delta_target" -var seed "$seed" -var aspect "$aspect" -var state "$state"
    kill "$watcher" 2>/dev/null; watcher=""
    grep -h "servo update\|saved:\|undamped steps:" "$state.log" | tail -3 | sed 's/^/    /'
    [ -f "$state.restart" ] || { echo "stage sigma' = $sigma Pa did not converge, see $state.log" >&2; exit 1; }
    [ "$frictionless" = 1 ] || grep -q '^held 1 ' "$state.undamped.txt" 2>/dev/null || {
      echo "state $state does not hold sigma' = $sigma Pa without damping: $(cat "$state.undamped.txt" 2>/dev/null)" >&2; exit 1; }
    if [ "$frictionless" = 1 ]; then  # a start, not an equilibrium state: measured, not checked
      "$BUILD/packing-state" --state "$state" --label "$packing S_q=$S_q sigma=$sigma mu=0" --summary "$state.summary.tmp" | head -2
    else
      "$BUILD/packing-state" --state "$state" --sigma "$sigma" "${check[@]}" --label "$packing S_q=$S_q sigma=$sigma" --summary "$state.summary.tmp" \
        || { echo "state $state is not in equilibrium at sigma' = $sigma Pa" >&2; exit 1; }
    fi
    mv "$state.summary.tmp" "$state.summary.csv"
    done_here=$((done_here + 1))
    now=$(date +%s)
    echo "    stage took $((now - t0)) s; elapsed $((now - started)) s; ETA $(( (now - started) / done_here * (total - i - 1) )) s for $((total - i - 1)) more"
  fi
  restart_in="$state.restart"
  z_top=$(awk '$1 == "z_top" { print $2 }' "$state.walls.txt")
done
