#!/usr/bin/env bash
# compare_realizations.sh A.csv B.csv E_REL CN_REL: two random packings made by the same protocol (e.g.
# serial and 2 MPI ranks, whose different force summation order makes another realization of a chaotic
# process) agree as realizations do: void ratio within relative E_REL, C_N without rattlers within CN_REL.
set -euo pipefail
paste -d, <(sed -n 2p "$1") <(sed -n 2p "$2") | awk -F, -v te="$3" -v tc="$4" -v n="$(head -1 "$1" | tr ',' '\n' | wc -l)" '{
  de = $(13 + n) / $13 - 1; dc = $(16 + n) / $16 - 1
  ok = (de < 0 ? -de : de) <= te && (dc < 0 ? -dc : dc) <= tc
  printf "e %.4f vs %.4f (%+.2f %%, held %.1f %%), C_N without rattlers %.3f vs %.3f (%+.2f %%, held %.1f %%): %s\n",
         $13, $(13 + n), 100 * de, 100 * te, $16, $(16 + n), 100 * dc, 100 * tc, ok ? "same packing statistics" : "DIFFERENT"
  exit !ok }'
