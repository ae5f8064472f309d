#!/usr/bin/env bash
# Cost of the paper-scale FCC study (3,200 spheres, 3 S_q x 6 stresses) at the default time step against
# the paper's 1e-9 s (a benchmark, not a test). The default-step study is run in full (scripts/study.sh);
# the 1e-9 s study is extrapolated from measured steps per second: the smooth 0.1 MPa wave's plan run
# at 1e-9 s for MEASURE_STEPS steps (whole stability-check chunks of them) gives the rate, times the
# steps each wave needs (bench-figures fcc-cost: the figures and OUT/extrapolation.csv). Prints the
# ratio. (The rate run had no wave plan since the wave deck took its numbers from wave-plan, and
# could not start; it now runs the study's own plan.)
#   bench/fcc_study_cost.sh [OUT] [MEASURE_STEPS]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=${1:-fcc_study_cost}; measure=${2:-20000}; fine_dt=1e-9  # the paper's time step [s]
mkdir -p "$out"
start=$(date +%s.%N)
bash "$ROOT/scripts/study.sh" --out "$out/study" --packings fcc --vtk-dt 0 > "$out/study.txt"
printf 'start %s\nend %s\n' "$start" "$(date +%s.%N)" > "$out/study.clock"
# rate at 1e-9 s: a short run of the smooth 0.1 MPa wave (its plan, with the fine step and MEASURE steps;
# the rate per step hardly depends on S_q or sigma)
plan=$(ls "$out"/study/waves/fcc_Sq0_*.plan.liggghts | head -1); wave=${plan%.plan.liggghts}
state=$(awk '$1 == "state" { print $2 }' "$wave.wave.txt")
run_liggghts 1 "$out/rate.log" "$DECKS/wave.liggghts" -var plan "$plan" -var state "$state" -var out "$out/rate" \
  -var dt "$fine_dt" -var t_end "$("$BUILD/bench-figures" fine-run --measure "$measure" --fine-dt "$fine_dt")" -var vtk_dt 0
"$BUILD/bench-figures" fcc-cost --dir "$out" --fine-dt "$fine_dt"
