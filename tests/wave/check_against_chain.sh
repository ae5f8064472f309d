#!/usr/bin/env bash
# check_against_chain.sh RUN CHAIN TOL: V_P-P and V_dL/dt of a LIGGGHTS wave run equal those of the
# layer-chain reference (lattice-chain, same lattice and pulse: dispersion and walls included) within
# relative TOL, and P-P and dL/dt agree within 3 % (paper: "within 3 %").
set -euo pipefail
here=$(dirname "$0")
status=0
for m in p-p dl-dt; do
  a=$("$here/velocity_of.sh" "$1.velocity.csv" $m); b=$("$here/velocity_of.sh" "$2.velocity.csv" $m)
  awk -v a="$a" -v b="$b" -v t="$3" -v m=$m 'BEGIN { d = a / b - 1; printf "%s: LIGGGHTS %.4f m/s, layer chain %.4f m/s, difference %.4f %% (tolerance %.2f %%)\n", m, a, b, 100 * d, 100 * t; exit (d < -t || d > t) }' || status=1
done
pp=$("$here/velocity_of.sh" "$1.velocity.csv" p-p); dl=$("$here/velocity_of.sh" "$1.velocity.csv" dl-dt)
awk -v a="$pp" -v b="$dl" 'BEGIN { d = a / b - 1; printf "P-P against dL/dt: %.3f %% (tolerance 3 %%)\n", 100 * d; exit (d < -0.03 || d > 0.03) }' || status=1
exit $status
