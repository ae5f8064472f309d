#!/usr/bin/env bash
# Benchmark (not a test): a log-normal spread of roughness against one roughness per row. Runs
# studies/roughness-spread.toml (2,000-sphere RDP, mean S_q 0 and 1 um, cv 0.5) and the same study with
# --set particles.roughness_cv=0.0, then results-compare prints V_S and G0 of each state under both with
# their ratio. The smooth rows are the same study (a spread of zero roughness is zero): their ratio is 1.
#   bench/compare_roughness_spread.sh [--np 2] [--out runs/compare-roughness-spread]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
np=2; out=$ROOT/runs/compare-roughness-spread
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case $1 in
    --np) np=$2 ;; --out) out=$2 ;;
    *) die "unknown option $1 (bench/compare_roughness_spread.sh [--np N] [--out DIR])" ;;
  esac
  shift 2
done
mkdir -p "$out"
for variant in spread uniform; do
  set_cv=(); [ $variant = uniform ] && set_cv=(--set particles.roughness_cv=0.0)
  echo "== studies/roughness-spread.toml, $variant ($(date +%T))"
  child bash "$ROOT/scripts/study.sh" "$ROOT/studies/roughness-spread.toml" --np "$np" --out "$out/$variant" "${set_cv[@]}" \
    > "$out/$variant.txt" 2>&1 || die "the $variant study failed (see $out/$variant.txt)"
done
"$BUILD/results-compare" --a "$out/uniform" --a-label uniform --b "$out/spread" --b-label spread --out "$out/comparison"
for state in "$out"/spread/states/*/*.manifest.toml; do
  "$BUILD/roughness-types" --state "${state%.manifest.toml}"
done
