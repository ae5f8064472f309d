#!/usr/bin/env bash
# compare_realizations.sh A.csv B.csv E_REL CN_REL: two random packings made by the same protocol (e.g.
# serial and 2 MPI ranks, whose different force summation order makes another realization of a chaotic
# process) agree as realizations do: void ratio within relative E_REL, C_N without rattlers within CN_REL.
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
awk -v ea="$(csv_value "$1" void_ratio)" -v eb="$(csv_value "$2" void_ratio)" \
    -v ca="$(csv_value "$1" C_N_without_rattlers)" -v cb="$(csv_value "$2" C_N_without_rattlers)" -v te="$3" -v tc="$4" 'BEGIN {
  if (ea == "" || eb == "" || ca == "" || cb == "") { print "a summary lacks void_ratio or C_N_without_rattlers"; exit 1 }
  de = eb / ea - 1; dc = cb / ca - 1
  ok = (de < 0 ? -de : de) <= te && (dc < 0 ? -dc : dc) <= tc
  printf "e %.4f vs %.4f (%+.2f %%, held %.1f %%), C_N without rattlers %.3f vs %.3f (%+.2f %%, held %.1f %%): %s\n",
         ea, eb, 100 * de, 100 * te, ca, cb, 100 * dc, 100 * tc, ok ? "same packing statistics" : "DIFFERENT"
  exit !ok }'
