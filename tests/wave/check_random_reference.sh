#!/usr/bin/env bash
# check_random_reference.sh REFERENCE.csv PACKING RUN STATE: the V_S of a small random packing against the
# stored reference (tests/reference/random_small_vs.csv: how it was made and its tolerance are in that
# file), and the paper's result that the analytical model (homogeneous forces, the state's e and C_N)
# gives a larger G0 than the DEM.
set -euo pipefail
here=$(dirname "$0"); source "$here/../../scripts/lib.sh"; ref=$1; packing=$2; run=$3; state=$4; build=${LIGGGHTS_ROUGH_BUILD:?}
status=0
for m in p-p dl-dt; do
  v=$("$here/velocity_of.sh" "$run.velocity.csv" $m)
  line=$(awk -F, -v p="$packing" -v m=$m '$1 == p && $2 == m { print $3, $4 }' "$ref")
  [ -n "$line" ] || { echo "no reference for $packing $m in $ref" >&2; exit 1; }
  set -- $line
  awk -v v="$v" -v r="$1" -v t="$2" -v m=$m -v p="$packing" 'BEGIN { d = v / r - 1; printf "%s %s: %.3f m/s, reference %.3f m/s, difference %.3f %% (tolerance %.1f %%)\n", p, m, v, r, 100 * d, 100 * t; exit (d < -t || d > t) }' || status=1
done
tmp=$(mktemp -d)
echo "packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz" > "$tmp/results.csv"
echo "$packing,0,1e5,0,$(csv_value "$state.summary.csv" void_ratio),$(csv_value "$state.summary.csv" C_N),$("$here/velocity_of.sh" "$run.velocity.csv" p-p),,," >> "$tmp/results.csv"
"$build/g0-table" --results "$tmp/results.csv" --out "$tmp/g0" --no-plot > /dev/null
awk -F, 'NR == 2 { printf "G0 DEM %.1f MPa, analytic %.1f MPa: analytic/DEM = %.3f (paper: the analytic model overestimates)\n", $11, $12, $13; exit !($13 > 1) }' "$tmp/g0.csv" || status=1
rm -rf "$tmp"
exit $status
