#!/usr/bin/env bash
# Prepares FCC states: for each S_q and sigma', computes the pre-stressed geometry with the law's inverse
# (rough-law fcc-state), builds the lattice in LIGGGHTS (decks/prepare_fcc.liggghts), saves the state and
# checks its equilibrium (packing-state). States already saved and checked are kept (resumable).
#   scripts/prepare-fcc.sh [--out DIR] [--S_q "0 0.5e-6 1e-6"] [--sigma "1e5 2e5 3e5 5e5 1e6 1e7"]
#                          [--layers-z 200] [--layers-xy 4] [--np 1]
set -euo pipefail
source "$(dirname "$0")/lib.sh"
out=fcc_states; roughness="0 0.5e-6 1e-6"; stresses="1e5 2e5 3e5 5e5 1e6 1e7"; layers=200; layers_xy=4; np=1
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2 ;; --S_q) roughness=$2 ;; --sigma) stresses=$2 ;; --layers-z) layers=$2 ;; --layers-xy) layers_xy=$2 ;; --np) np=$2 ;;
    -h|--help) sed -n 2,7p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
[[ $layers =~ ^[0-9]+$ ]] && [ "$layers" -ge 2 ] || die "--layers-z must be an integer >= 2, got '$layers'"
[[ $layers_xy =~ ^[0-9]+$ ]] && [ "$layers_xy" -ge 2 ] || die "--layers-xy must be an integer >= 2, got '$layers_xy'"
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
for s in $roughness; do is_number "$s" || die "--S_q: '$s' is not a number"; done
for s in $stresses; do is_number "$s" || die "--sigma: '$s' is not a number"; done
mkdir -p "$out"
for S_q in $roughness; do
  for sigma in $stresses; do
    state="$out/fcc_Sq${S_q}_sigma${sigma}"
    if [ -f "$state.summary.csv" ] && [ -f "$state.restart" ]; then echo "kept   $state"; continue; fi
    "$BUILD/rough-law" fcc-state --S_q "$S_q" --sigma "$sigma" --layers-z "$layers" --layers-xy "$layers_xy" --out "$state.geometry.liggghts" \
      || die "cannot build the FCC geometry for S_q=$S_q sigma'=$sigma"
    run_liggghts "$np" "$state.log" "$DECKS/prepare_fcc.liggghts" -var geometry "$state.geometry.liggghts" \
      -var S_q "$S_q" -var layers_z "$layers" -var layers_xy "$layers_xy" -var sigma "$sigma" -var state "$state"
    "$BUILD/packing-state" --state "$state" --sigma "$sigma" --label "fcc S_q=$S_q sigma=$sigma" --summary "$state.summary.tmp" \
      || { echo "state $state is not in equilibrium at sigma' = $sigma" >&2; exit 1; }
    mv "$state.summary.tmp" "$state.summary.csv"
  done
done
