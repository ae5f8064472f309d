#!/usr/bin/env bash
# Benchmark (not a test): a log-normal spread of roughness against one roughness per row. Runs
# studies/roughness-spread.toml (2,000-sphere RDP, mean S_q 0 and 1 um, cv 0.5) and the same study with
# --set particles.roughness_cv=0.0, then results-compare prints V_S and G0 of each state under both with
# their ratio. The smooth rows are the same study (a spread of zero roughness is zero): their ratio is 1.
#   bench/compare_roughness_spread.sh [--np 2] [--out runs/compare-roughness-spread]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
source "$ROOT/bench/compare_studies.sh"
compare_options "$ROOT/runs/compare-roughness-spread" "bench/compare_roughness_spread.sh [--np N] [--out DIR]" "$@"
compare_run spread "studies/roughness-spread.toml, spread" "$ROOT/studies/roughness-spread.toml"
compare_run uniform "studies/roughness-spread.toml, uniform" "$ROOT/studies/roughness-spread.toml" --set particles.roughness_cv=0.0
"$BUILD/results-compare" --a "$out/uniform" --a-label uniform --b "$out/spread" --b-label spread --out "$out/comparison"
for state in "$out"/spread/states/*/*.manifest.toml; do
  "$BUILD/roughness-types" --state "${state%.manifest.toml}"
done
