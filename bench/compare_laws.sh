#!/usr/bin/env bash
# Benchmark (not a test): the Cavarretta law against the paper's on one scene. Runs studies/main-job.toml
# (the paper's law) and studies/cavarretta.toml (law.model = "rough/cavarretta", the same scene), then
# results-compare prints V_S and G0 of each state under both laws with their ratio, and the exponent n
# of each roughness. A minute or two on 2 cores.
#   bench/compare_laws.sh [--np 2] [--out runs/compare-laws]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
np=2; out=$ROOT/runs/compare-laws
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case $1 in
    --np) np=$2 ;; --out) out=$2 ;;
    *) die "unknown option $1 (bench/compare_laws.sh [--np N] [--out DIR])" ;;
  esac
  shift 2
done
mkdir -p "$out"
for law in main-job cavarretta; do
  echo "== studies/$law.toml ($(date +%T))"
  child bash "$ROOT/scripts/study.sh" "$ROOT/studies/$law.toml" --np "$np" --out "$out/$law" > "$out/$law.txt" 2>&1 ||
    die "studies/$law.toml failed (see $out/$law.txt)"
done
"$BUILD/results-compare" --a "$out/main-job" --a-label paper --b "$out/cavarretta" --b-label Cavarretta --out "$out/comparison"
