#!/usr/bin/env bash
# Cost of the paper-scale FCC study (3,200 spheres, 3 S_q x 6 stresses) at the default time step against
# the paper's 1e-9 s (a benchmark, not a test). The default-step study is run in full (scripts/study.sh);
# the 1e-9 s study is extrapolated from measured steps per second: one wave per stress at 1e-9 s for
# MEASURE_STEPS steps gives the rate, times the steps each wave needs. Prints the ratio.
#   bench/fcc_study_cost.sh [OUT] [MEASURE_STEPS]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=${1:-fcc_study_cost}; measure=${2:-20000}
mkdir -p "$out"
t0=$(date +%s.%N)
bash "$ROOT/scripts/study.sh" --out "$out/study" --packings fcc --vtk-dt 0 > "$out/study.txt"
t1=$(date +%s.%N)
default_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
# steps of each default wave and of the same wave at 1e-9 s
total_fine=0; total_default_steps=0
echo "wave,dt_default,steps_default,steps_at_1e-9,rate_1e-9_steps_per_s" > "$out/extrapolation.csv"
for log in "$out"/study/waves/*.log; do
  w=${log%.log}
  dt=$(awk '$1 == "dt" { print $2 }' "$w.wave.txt"); t_end=$(awk '$1 == "t_end" { print $2 }' "$w.wave.txt")
  steps=$(awk -v t="$t_end" -v d="$dt" 'BEGIN { printf "%d", t / d }')
  fine=$(awk -v t="$t_end" 'BEGIN { printf "%d", t / 1e-9 }')
  echo "$(basename "$w"),$dt,$steps,$fine" >> "$out/extrapolation.csv"
done
# rate at 1e-9 s: a short run of the smooth 0.1 MPa state (the rate per step hardly depends on S_q or sigma)
state=$(ls "$out"/study/states/fcc/*.restart | grep Sq0_ | head -1); state=${state%.restart}
run_liggghts 1 "$out/rate.log" "$DECKS/wave.liggghts" -var state "$state" -var out "$out/rate" -var z_top "$(awk '$1 == "z_top" { print $2 }' "$state.walls.txt")" \
  -var S_q 0 -var dt 1e-9 -var t_end "$(awk -v n="$measure" 'BEGIN { print n * 1e-9 }')" -var vtk_dt 0 -var check_dt 1e-6
rate=$(awk -v n="$measure" '/^Loop time of/ { s += $4 } END { printf "%.1f", n / s }' "$out/rate.log")
fine_s=$(awk -F, -v r="$rate" 'NR > 1 { s += $4 / r } END { printf "%.0f", s }' "$out/extrapolation.csv")
loop_default=$(cat "$out"/study/waves/*.log | awk '/^Loop time of/ { s += $4 } END { printf "%.1f", s }')
echo "paper-scale FCC study, 18 waves: default step $default_s s wall (LIGGGHTS loops $loop_default s, preparation and postprocessing included)"
echo "at 1e-9 s: $rate steps/s measured over $measure steps -> $fine_s s of LIGGGHTS loops extrapolated"
awk -v a="$fine_s" -v b="$default_s" -v c="$loop_default" 'BEGIN { printf "ratio 1e-9 s / default: %.0f x (wall of the whole default study), %.0f x (loops only)\n", a / b, a / c }'
