#!/usr/bin/env bash
# Benchmark (not a test): the Cavarretta law against the paper's on one scene. Runs studies/main-job.toml
# (the paper's law) and studies/cavarretta.toml (law.model = "rough/cavarretta", the same scene), then
# results-compare prints V_S and G0 of each state under both laws with their ratio, and the exponent n
# of each roughness. A minute or two on 2 cores.
#   bench/compare_laws.sh [--np 2] [--out runs/compare-laws]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
source "$ROOT/bench/compare_studies.sh"
compare_options "$ROOT/runs/compare-laws" "bench/compare_laws.sh [--np N] [--out DIR]" "$@"
for law in main-job cavarretta; do
  compare_run "$law" "studies/$law.toml" "$ROOT/studies/$law.toml"
done
"$BUILD/results-compare" --a "$out/main-job" --a-label paper --b "$out/cavarretta" --b-label Cavarretta --out "$out/comparison"
