#!/usr/bin/env bash
# Benchmark (not a test): the total tangential form against the paper's incremental one on random
# packings. Runs studies/tangential-form.toml (law.tangential_form = "total") and the same study with
# --set law.tangential_form="incremental", then results-compare prints V_S and G0 of each state under
# both forms with their ratio. The frictionless RDP stage carries no tangential force in either form, so
# both RDP paths share their jammed 1 kPa packing and differ from the first frictional stage on.
#   bench/compare_tangential_forms.sh [--np 2] [--out runs/compare-tangential-forms]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
np=2; out=$ROOT/runs/compare-tangential-forms
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case $1 in
    --np) np=$2 ;; --out) out=$2 ;;
    *) die "unknown option $1 (bench/compare_tangential_forms.sh [--np N] [--out DIR])" ;;
  esac
  shift 2
done
mkdir -p "$out"
for form in incremental total; do
  echo "== studies/tangential-form.toml, law.tangential_form = $form ($(date +%T))"
  child bash "$ROOT/scripts/study.sh" "$ROOT/studies/tangential-form.toml" --np "$np" --out "$out/$form" \
    --set "law.tangential_form=\"$form\"" > "$out/$form.txt" 2>&1 || die "the $form study failed (see $out/$form.txt)"
done
"$BUILD/results-compare" --a "$out/incremental" --a-label incremental --b "$out/total" --b-label total --out "$out/comparison"
