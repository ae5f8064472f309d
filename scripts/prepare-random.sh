#!/usr/bin/env bash
# Prepares a random packing path (paper: RDP or RLP): a cloud compressed to 1 kPa (RDP with mu = 0, RLP
# with mu = 0.15), then mu = 0.15 and further isotropic compression, saving an equilibrium state at each
# sigma'. Each stage is one LIGGGHTS run (decks/prepare_random.liggghts) from the previous saved state,
# checked by packing-state before the next starts. Finished stages are kept: rerunning resumes after the
# last saved state, and a resumed path gives the same states as an uninterrupted one (each stage always
# starts from the saved restart file).
#   scripts/prepare-random.sh --packing rdp|rlp [--study studies/paper.toml] [--n N] [--S_q M]
#                             [--sigma "1e5 ... 1e7"] [--out DIR] [--np 1] [--seed S] [--aspect A] [--replace]
#                             [--start STATE]
# The material, friction, sizes and stresses come from the study file (the flags override them; S_q
# defaults to the study's first roughness value: a path has one); the
# planner (study-plan random-stage) computes each stage's numbers and writes its include and manifest.
# --aspect is the cloud's length over its width (paper: about 10); the width is periodic.
# A stage already made from the same inputs (and the same previous state) is kept; one made from other
# inputs is refused with the differences (--replace makes it and every later stage again).
# For RDP the frictionless cloud is first taken to 1 kPa within 3 % without an equilibrium requirement
# (state ${packing}_sigma1e3_frictionless); mu is then raised and the 1 kPa state made static.
# The 1 kPa state starts the path but is not one of the paper's states: the servo holds it to the same
# 0.8 % and net-contact-force ratio 2e-4 as the others, but it must only stay within 3 % without damping
# (frictionless packings at 1 kPa are barely jammed). Every later state must stay within 1 %.
# --start STATE: the path starts from STATE, a saved state of the same packing made by another path
# (study file: samples.shared_start, README), instead of from a cloud: its first stage makes the 1 kPa
# state with this path's law and mu = 0.15 from STATE's spheres, and the later stages follow as usual;
# with samples.shared_start_remade = false its first stage is the first stress, compressed from STATE.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
study=$ROOT/studies/paper.toml; packing=""; S_q=""; stresses=""; out=""; np=1; replace=(); sizes=(); start=""
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n 2,25p "$0"; exit 0 ;;
    --replace) replace=(--replace); shift; continue ;;
  esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --study) study=$2 ;; --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) stresses=$2 ;; --out) out=$2 ;; --np) np=$2 ;;
    --start) start=$2 ;;
    --n) sizes+=(--n "$2") ;; --seed) sizes+=(--seed "$2") ;; --aspect) sizes+=(--aspect "$2") ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
case $packing in rdp|rlp) ;; *) die "--packing must be rdp or rlp, got '$packing'" ;; esac
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
"$BUILD/study-plan" check "$study" > /dev/null || exit 2
[ -n "$S_q" ] || S_q=$("$BUILD/study-plan" get "$study" "particles.roughness[0]")  # one roughness per path: the study's first
[ -n "$stresses" ] || stresses=$("$BUILD/study-plan" get "$study" stress.mean)
[ -n "$out" ] || out=${packing}_Sq${S_q}
safe_path --out "$out"

# Progress within a stage: the servo's latest progress line (every 10 updates) from LIGGGHTS' screen
# output, shown every 30 s when it changed.
# The watcher ends with its script, whatever ended that (it checks every second; no sleep outlives it by
# more than that second).
watch_servo() {
  local screen=$1 last="" script=$$ tick=0
  while kill -0 "$script" 2> /dev/null; do
    sleep 1 < /dev/null > /dev/null 2>&1  # (sleep holds no pipe of the caller when killed)
    tick=$((tick + 1))
    [ "$tick" -lt 30 ] && continue
    tick=0
    local line; line=$(grep "^servo update" "$screen" 2>/dev/null | tail -1 | cut -c1-170 || true)
    [ -n "$line" ] && [ "$line" != "$last" ] && echo "    ... $line" && last=$line
  done
}
watcher=""
trap '[ -n "$watcher" ] && kill "$watcher" 2>/dev/null' EXIT

# RDP: the frictionless cloud is first brought to 1 kPa without being held to equilibrium (barely jammed
# frictionless packings keep creeping), then mu is raised and the 1 kPa state is made static.
stages=("1e3" $stresses)
[ "$packing" = rdp ] && stages=("1e3_frictionless" "1e3" $stresses)
previous=(); path=""
if [ -n "$start" ]; then
  [ -f "$start.manifest.toml" ] || die "--start $start: no finished state there (no $start.manifest.toml)"
  stages=("1e3" $stresses); previous=(--previous "$start")
  [ "$("$BUILD/study-plan" get "$study" samples.shared_start_remade)" = true ] || stages=($stresses)
fi
total=${#stages[@]}
started=$SECONDS
for i in "${!stages[@]}"; do
  name=${stages[$i]}
  path="$path $name"
  state="$out/${packing}_sigma${name}"
  decision=$("$BUILD/study-plan" random-stage --study "$study" --packing "$packing" --S_q "$S_q" --stage "$name" --path "$path" \
             "${previous[@]}" "${sizes[@]}" "${replace[@]}" --out "$state") || exit 2
  if [ "$decision" = keep ]; then
    echo "[$((i + 1))/$total] kept $state"
  else
    echo "[$((i + 1))/$total] $packing sigma' = $name Pa ($np rank(s)) ..."
    t0=$SECONDS
    watch_servo "$state.log.screen" & watcher=$!
    run_liggghts "$np" "$state.log" "$DECKS/prepare_random.liggghts" -var inputs "$state.inputs.liggghts" -var state "$state"
    kill "$watcher" 2>/dev/null; watcher=""
    grep -h "servo update\|saved:\|undamped steps:\|no undamped check" "$state.log" | tail -3 | sed 's/^/    /'
    if [ -f "$state.unstable.txt" ]; then   # the deck's guard stopped the stage (it ends normally then)
      echo "prepare-random.sh: stage sigma' = $name Pa stopped: $(cat "$state.unstable.txt")" >&2; exit 3
    fi
    [ -f "$state.restart" ] || { echo "stage sigma' = $name Pa did not converge, see $state.log" >&2; exit 1; }
    # the stage's acceptance (held undamped, equilibrium limits) is in its planned inputs
    "$BUILD/packing-state" --state "$state" --acceptance "$state.inputs.toml" --label "$packing S_q=$S_q sigma=$name" \
      --summary "$state.summary.tmp" || { echo "state $state is not in equilibrium at sigma' = $name Pa" >&2; exit 1; }
    mv "$state.summary.tmp" "$state.summary.csv"
    "$BUILD/study-plan" finish --result "$state"
    echo "    stage took $((SECONDS - t0)) s; elapsed $((SECONDS - started)) s; $((total - i - 1)) stage(s) to go"
  fi
  previous=(--previous "$state")
done
