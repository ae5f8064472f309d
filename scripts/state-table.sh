#!/usr/bin/env bash
# Collects the state summaries (packing-state *.summary.csv) of a preparation folder into one CSV and a
# Markdown table like the paper's Tables 1-2: void ratio e and mean coordination number C_N (rattlers
# included, and without them) against sigma' and S_q.
#   scripts/state-table.sh DIR    -> DIR/states.csv and DIR/states.md (also printed)
set -euo pipefail
dir=${1:?usage: state-table.sh DIR}
files=("$dir"/*.summary.csv)
[ -f "${files[0]}" ] || { echo "state-table.sh: no *.summary.csv in $dir" >&2; exit 2; }
head -1 "${files[0]}" > "$dir/states.csv"
for f in "${files[@]}"; do sed -n 2p "$f"; done | sort -t, -k1,1 >> "$dir/states.csv"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { split($1, w, " "); rows[NR] = sprintf("| %s | %s | %.0f | %.4f | %.3f | %.3f | %.2f | %.3g |", w[1], substr(w[2], 5),
      ($col["sigma_xx"] + $col["sigma_yy"] + $col["sigma_zz"]) / 3, $col["void_ratio"], $col["C_N"], $col["C_N_without_rattlers"],
      100 * $col["fraction_12_contacts"], $col["unbalanced_force_ratio"]) }
  END { for (i = 2; i <= NR; i++) print rows[i] }' "$dir/states.csv" | sort -t'|' -k2,2 -k3,3g -k4,4g > "$dir/states.rows"
{ echo "| packing | S_q [m] | mean stress [Pa] | e | C_N | C_N (no rattlers) | 12 contacts [%] | unbalanced |"
  echo "|---|---|---|---|---|---|---|---|"; cat "$dir/states.rows"; } | tee "$dir/states.md"
rm -f "$dir/states.rows"
