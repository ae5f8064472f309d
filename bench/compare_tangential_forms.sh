#!/usr/bin/env bash
# Benchmark (not a test): the total tangential form against the paper's incremental one on random
# packings. Runs studies/tangential-form.toml (law.tangential_form = "total") and the same study with
# --set law.tangential_form="incremental", then results-compare prints V_S and G0 of each state under
# both forms with their ratio. The frictionless RDP stage carries no tangential force in either form, so
# both RDP paths share their jammed 1 kPa packing and differ from the first frictional stage on.
#   bench/compare_tangential_forms.sh [--np 2] [--out runs/compare-tangential-forms]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
source "$ROOT/bench/compare_studies.sh"
compare_options "$ROOT/runs/compare-tangential-forms" "bench/compare_tangential_forms.sh [--np N] [--out DIR]" "$@"
for form in incremental total; do
  compare_run "$form" "studies/tangential-form.toml, law.tangential_form = $form" "$ROOT/studies/tangential-form.toml" \
    --set "law.tangential_form=\"$form\""
done
"$BUILD/results-compare" --a "$out/incremental" --a-label incremental --b "$out/total" --b-label total --out "$out/comparison"
