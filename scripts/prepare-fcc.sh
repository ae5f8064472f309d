#!/usr/bin/env bash
# Prepares FCC states: for each S_q and sigma', the planner (study-plan fcc-state) computes the
# pre-stressed geometry from the study file's material with the law's inverse and writes the deck's
# include and the state's manifest; LIGGGHTS builds the lattice (decks/prepare_fcc.liggghts), saves the
# state, and packing-state checks its equilibrium. A state already made from the same inputs is kept;
# one made from other inputs is refused with the differences (--replace makes it again).
#   scripts/prepare-fcc.sh [--study studies/paper.toml] [--out DIR] [--S_q "0 0.5e-6 1e-6"]
#                          [--sigma "1e5 ... 1e7"] [--layers-z N] [--layers-xy N] [--np 1] [--replace]
# S_q, sigma' and the layers default to the study file's.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
study=$ROOT/studies/paper.toml; out=fcc_states; roughness=; stresses=; layer_args=(); np=1; replace=()
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    --replace) replace=(--replace); shift; continue ;;
  esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --study) study=$2 ;; --out) out=$2 ;; --S_q) roughness=$2 ;; --sigma) stresses=$2 ;;
    --layers-z) layer_args+=(--layers-z "$2") ;; --layers-xy) layer_args+=(--layers-xy "$2") ;; --np) np=$2 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
safe_path --out "$out"
"$BUILD/study-plan" check "$study" > /dev/null || exit 2
[ -n "$roughness" ] || roughness=$("$BUILD/study-plan" get "$study" particles.roughness)
[ -n "$stresses" ] || stresses=$("$BUILD/study-plan" get "$study" stress.mean)
read -r -a ratios <<< "$("$BUILD/study-plan" get "$study" stress.ratios)"   # sigma_x / sigma_z, sigma_y / sigma_z
for S_q in $roughness; do
  for sigma in $stresses; do
    state=$out/fcc_Sq$("$BUILD/study-plan" name "$S_q")_sigma$("$BUILD/study-plan" name "$sigma")
    decision=$("$BUILD/study-plan" fcc-state --study "$study" --S_q "$S_q" --sigma "$sigma" "${layer_args[@]}" "${replace[@]}" --out "$state") || exit 2
    if [ "$decision" = keep ]; then echo "kept   $state"; continue; fi
    run_liggghts "$np" "$state.log" "$DECKS/prepare_fcc.liggghts" -var inputs "$state.inputs.liggghts" -var state "$state"
    "$BUILD/packing-state" --state "$state" --sigma "$sigma" --ratios "${ratios[@]}" --label "fcc S_q=$S_q sigma=$sigma" --summary "$state.summary.tmp" \
      || { echo "state $state is not in equilibrium at sigma' = $sigma" >&2; exit 1; }
    mv "$state.summary.tmp" "$state.summary.csv"
    "$BUILD/study-plan" finish --result "$state"
    echo "made   $state"
  done
done
