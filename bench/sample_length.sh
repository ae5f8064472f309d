#!/usr/bin/env bash
# How short can the FCC sample be? (a benchmark, not a test) V_S by P-P and dL/dt of the layer chain
# (lattice-chain: the lattice's response, tested against LIGGGHTS to 0.1 %) for a series of lengths, against
# the paper's 200 layers, at the given S_q and stresses. A plane wave in a perfect lattice is uniform over
# the cross-section, so the periodic width (4 x 4 spheres) cannot matter; only the length does.
# Writes OUT/length.csv.   bench/sample_length.sh [OUT] [S_q list] [sigma list] [layers list]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=${1:-sample_length}; roughness=${2:-"0 1e-6"}; stresses=${3:-"1e5 1e6 1e7"}; lengths=${4:-"20 40 60 80 120 160 200 300"}
mkdir -p "$out"
echo "S_q,sigma,layers,V_pp,V_dl,err_pp_percent,err_dl_percent" > "$out/length.csv"
for q in $roughness; do
  for s in $stresses; do
    ref_pp=; ref_dl=
    for L in 200 $lengths; do
      "$BUILD/lattice-chain" --S_q "$q" --sigma "$s" --layers-z "$L" --dt 2e-8 --out "$out/c" > /dev/null
      "$BUILD/wave-velocity" --run "$out/c" --no-plot > /dev/null || true
      pp=$(awk -F, '$1 == "p-p" && $5 == "ok" { print $2 }' "$out/c.velocity.csv"); dl=$(awk -F, '$1 == "dl-dt" && $5 == "ok" { print $2 }' "$out/c.velocity.csv")
      if [ -z "$ref_pp" ]; then ref_pp=$pp; ref_dl=$dl; continue; fi
      awk -v q="$q" -v s="$s" -v L="$L" -v a="$pp" -v b="$dl" -v ra="$ref_pp" -v rb="$ref_dl" \
        'BEGIN { printf "%s,%s,%s,%s,%s,%.3f,%.3f\n", q, s, L, a, b, (a != "" ? 100 * (a / ra - 1) : 0), (b != "" ? 100 * (b / rb - 1) : 0) }' >> "$out/length.csv"
    done
  done
done
rm -f "$out"/c.*
column -t -s, "$out/length.csv"
