#!/usr/bin/env bash
# compare_summaries.sh A.csv B.csv REL: the stresses, void ratio and coordination numbers of two state
# summaries (packing-state) agree to relative REL (absolute REL times sigma' for near-zero shear stresses).
set -euo pipefail
paste -d, <(sed -n 2p "$1") <(sed -n 2p "$2") | awk -F, -v rel="$3" -v n="$(head -1 "$1" | tr ',' '\n' | wc -l)" '
  BEGIN { split("5 6 7 11 12 13 15 16", cols, " ") }
  { scale = ($5 + $6 + $7) / 3; bad = 0
    for (i in cols) { c = cols[i]; a = $c; b = $(c + n); tol = rel * (c <= 12 ? scale : (a < 0 ? -a : a))
      d = a - b; if (d < 0) d = -d
      if (d > tol) { printf "column %d differs: %.10g vs %.10g\n", c, a, b; bad = 1 } }
    printf "stresses, e and C_N agree to %g: %s\n", rel, bad ? "no" : "yes"; exit bad }'
