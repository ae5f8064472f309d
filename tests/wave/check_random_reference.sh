#!/usr/bin/env bash
# check_random_reference.sh REFERENCE.csv PACKING RUN STATE: the V_S of a small random packing against the
# stored reference (tests/reference/random_small_vs.csv: how it was made and its tolerance are in that
# file), and the paper's result that the analytical model (homogeneous forces, the state's e and C_N)
# gives a larger G0 than the DEM. Columns are read by name.
set -euo pipefail
here=$(dirname "$0"); source "$here/../../scripts/lib.sh"; ref=$1; packing=$2; run=$3; state=$4; build=${LIGGGHTS_ROUGH_BUILD:?}
status=0
for m in p-p dl-dt; do
  v=$("$here/velocity_of.sh" "$run.velocity.csv" $m)
  awk -F, -v p="$packing" -v m=$m -v v="$v" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["packing"] == p && $c["method"] == m { found = 1; r = $c["V_S_m_per_s"]; t = $c["relative_tolerance"]; d = v / r - 1
      printf "%s %s: %.3f m/s, reference %.3f m/s, difference %.3f %% (tolerance %.1f %%)\n", p, m, v, r, 100 * d, 100 * t; bad = (d < -t || d > t) }
    END { if (!found) print "no reference for " p " " m; exit (!found || bad) }' "$ref" || status=1
done
tmp=$(mktemp -d)
echo "packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz" > "$tmp/results.csv"
echo "$packing,0,1e5,0,$(csv_value "$state.summary.csv" void_ratio),$(csv_value "$state.summary.csv" C_N),$("$here/velocity_of.sh" "$run.velocity.csv" p-p),,," >> "$tmp/results.csv"
"$build/g0-table" --results "$tmp/results.csv" --out "$tmp/g0" --no-plot > /dev/null
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 2 { r = $c["G0_ratio_analytic_over_dem"]; printf "G0 DEM %.1f MPa, analytic %.1f MPa: analytic/DEM = %.3f (paper: the analytic model overestimates)\n", $c["G0_MPa"], $c["G0_analytic_MPa"], r; exit !(r > 1) }' "$tmp/g0.csv" || status=1
rm -rf "$tmp"
exit $status
