#!/usr/bin/env bash
# The incremental (rough) and total-displacement (stock history) tangential forms differ by a term
# second order in the perturbation, so their difference relative to v_0 must grow about tenfold when
# v_0 grows tenfold (1e-5 -> 1e-4 m/s). Accepts a ratio between 5 and 20.
set -euo pipefail
compare=$1
small=$("$compare" --a rough_rough_1e-5_mu0.2.dump --b hertz_history_1e-5_mu0.2.dump --columns vx,vy,vz --scale 1e-5 | awk '{print $NF}')
large=$("$compare" --a rough_rough_1e-4_mu0.2.dump --b hertz_history_1e-4_mu0.2.dump --columns vx,vy,vz --scale 1e-4 | awk '{print $NF}')
awk -v s="$small" -v l="$large" 'BEGIN {
  r = l / s; printf "relative difference %.3g at v_0 = 1e-5, %.3g at 1e-4: ratio %.2f (expected 5..20)\n", s, l, r;
  exit !(r > 5 && r < 20) }'
