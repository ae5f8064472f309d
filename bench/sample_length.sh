#!/usr/bin/env bash
# How short can the FCC sample be? (a benchmark, not a test) V_S by P-P and dL/dt of the layer chain
# (lattice-chain: the lattice's response, tested against LIGGGHTS to 0.1 %) for a series of lengths, against
# the paper's 200 layers, at the given S_q and stresses. A plane wave in a perfect lattice is uniform over
# the cross-section, so the periodic width (4 x 4 spheres) cannot matter; only the length does.
# Writes OUT/length.csv (bench-figures length-table: each length against 200 layers; empty where a
# method had no answer).   bench/sample_length.sh [OUT] [S_q list] [sigma list] [layers list]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=${1:-sample_length}; roughness=${2:-"0 1e-6"}; stresses=${3:-"1e5 1e6 1e7"}; lengths=${4:-"20 40 60 80 120 160 200 300"}
mkdir -p "$out"
echo "S_q,sigma,layers,V_pp,V_dl" > "$out/length.raw"
for q in $roughness; do
  for s in $stresses; do
    for L in 200 $lengths; do
      "$BUILD/lattice-chain" --S_q "$q" --sigma "$s" --layers-z "$L" --dt 2e-8 --out "$out/c" > /dev/null
      "$BUILD/wave-velocity" --run "$out/c" --no-plot > /dev/null || true
      echo "$q,$s,$L,$(velocity_of "$out/c" p-p),$(velocity_of "$out/c" dl-dt)" >> "$out/length.raw"
    done
  done
done
rm -f "$out"/c.*
"$BUILD/bench-figures" length-table --raw "$out/length.raw" --out "$out/length.csv" --reference-layers 200
column -t -s, "$out/length.csv"
