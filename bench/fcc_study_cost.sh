#!/usr/bin/env bash
# Cost of the paper-scale FCC study (3,200 spheres, 3 S_q x 6 stresses) at the default time step against
# the paper's 1e-9 s (a benchmark, not a test). The default-step study is run in full (scripts/study.sh);
# the 1e-9 s study is extrapolated from measured steps per second: one wave per stress at 1e-9 s for
# MEASURE_STEPS steps gives the rate, times the steps each wave needs (bench-figures fcc-cost: the
# figures and OUT/extrapolation.csv). Prints the ratio.
#   bench/fcc_study_cost.sh [OUT] [MEASURE_STEPS]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=${1:-fcc_study_cost}; measure=${2:-20000}; fine_dt=1e-9  # the paper's time step [s]
mkdir -p "$out"
start=$(date +%s.%N)
bash "$ROOT/scripts/study.sh" --out "$out/study" --packings fcc --vtk-dt 0 > "$out/study.txt"
printf 'start %s\nend %s\n' "$start" "$(date +%s.%N)" > "$out/study.clock"
# rate at 1e-9 s: a short run of the smooth 0.1 MPa state (the rate per step hardly depends on S_q or sigma)
state=$(ls "$out"/study/states/fcc/*.restart | grep Sq0_ | head -1); state=${state%.restart}
run_liggghts 1 "$out/rate.log" "$DECKS/wave.liggghts" -var state "$state" -var out "$out/rate" -var z_top "$(awk '$1 == "z_top" { print $2 }' "$state.walls.txt")" \
  -var S_q 0 -var dt "$fine_dt" -var t_end "$("$BUILD/bench-figures" fine-run --measure "$measure" --fine-dt "$fine_dt")" -var vtk_dt 0 -var check_dt 1e-6
"$BUILD/bench-figures" fcc-cost --dir "$out" --measure "$measure" --fine-dt "$fine_dt"
