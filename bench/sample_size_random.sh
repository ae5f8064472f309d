#!/usr/bin/env bash
# How short or narrow can a random sample be? (a benchmark, not a test) For each nominal size L x W (in
# sphere diameters D; W is the periodic width) and each seed: a random packing prepared to sigma'
# (scripts/prepare-random.sh with n = 0.62 W^2 L / (pi/6) spheres and aspect L/W), then the paper's
# S-wave at the default step (scripts/wave.sh). Realizations differ (jamming is chaotic), so every size
# has several seeds; the summary gives the mean V_S, its standard error, and the difference from the
# reference size (the first of --sizes) in per cent with its standard error.
# Writes OUT/runs.csv (one row per realization) and OUT/sizes.csv (one row per size).
#   bench/sample_size_random.sh [--packing rdp] [--S_q 0] [--sigma 1e5] [--sizes "40x10 40x6 40x4 80x6 20x6"]
#                               [--seeds "15485863 49979687 67867967"] [--np 1] [--out sample_size_random]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
packing=rdp; S_q=0; sigma=1e5; sizes="40x10 40x6 40x4 80x6 20x6"; seeds="15485863 49979687 67867967"; np=1; out=sample_size_random
while [ $# -gt 0 ]; do
  case $1 in
    --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --sizes) sizes=$2 ;; --seeds) seeds=$2 ;;
    --np) np=$2 ;; --out) out=$2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
for s in $sizes; do [[ $s =~ ^[0-9]+(\.[0-9]+)?x[0-9]+(\.[0-9]+)?$ ]] || die "--sizes: '$s' is not LxW (in diameters, e.g. 40x6)"; done
mkdir -p "$out"
echo "L_over_D,W_over_D,seed,n,e,C_N_no_rattlers,V_pp,V_dl,V_xcorr" > "$out/runs.csv"
for size in $sizes; do
  L=${size%x*}; W=${size#*x}
  n=$("$BUILD/bench-figures" random-sample --length "$L" --width "$W" --print n)
  aspect=$("$BUILD/bench-figures" random-sample --length "$L" --width "$W" --print aspect)
  for seed in $seeds; do
    dir="$out/L${L}_W${W}_s$seed"
    echo "== $size D: $n spheres, aspect $aspect, seed $seed"
    bash "$ROOT/scripts/prepare-random.sh" --packing "$packing" --n "$n" --S_q "$S_q" --sigma "$sigma" --seed "$seed" \
      --aspect "$aspect" --np "$np" --out "$dir" > "$dir.prepare.txt" 2>&1 || { echo "   preparation failed: $dir.prepare.txt"; continue; }
    state="$dir/${packing}_sigma$sigma"
    bash "$ROOT/scripts/wave.sh" --state "$state" --packing random --S_q "$S_q" --sigma "$sigma" --vtk-dt 0 --np "$np" \
      --out "$dir/wave" > "$dir.wave.txt" 2>&1 || { echo "   wave failed: $dir.wave.txt"; continue; }
    row="$L,$W,$seed,$n,$(csv_value "$state.summary.csv" void_ratio),$(csv_value "$state.summary.csv" C_N_without_rattlers)"
    row="$row,$(velocity_of "$dir/wave" p-p),$(velocity_of "$dir/wave" dl-dt),$(velocity_of "$dir/wave" xcorr)"
    echo "$row" | tee -a "$out/runs.csv" | sed 's/^/   /'
  done
done
# per size: mean, standard error of the mean (sd / sqrt(k)); difference from the reference size with
# the standard errors combined in quadrature (bench-figures size-summary)
"$BUILD/bench-figures" size-summary --runs "$out/runs.csv" --out "$out/sizes.csv"
column -t -s, "$out/sizes.csv"
