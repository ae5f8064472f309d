#!/usr/bin/env bash
# check_energy_balance.sh STATE OUT: the S-wave through an FCC state at the default step (dt_crit / 4) and
# at half of it, both with the energy record (wave.sh --energy-dt), and their energy balances
# (wave-energy: kinetic + elastic - work of the transmitter, as a fraction of the wave's energy W_in).
# Reference, independent of the code: velocity Verlet on an oscillator of frequency w conserves a shadow
# energy, and the true energy departs from it by between 0 and (w dt)^2 / 4 of itself (docs/energy_balance.md),
# so the balance's largest excursion is of order (w dt)^2 / 8 at the pulse's frequency and scales as dt^2.
# Held: at the default step the largest |balance| is within a factor 2 of (2 pi f dt)^2 / 8 (the one-period
# pulse spreads its energy over 0-2f, and records every 1e-5 s catch the excursion's peaks only roughly),
# and halving the step divides it by 3 to 5 (dt^2: 4). Measured: 2.05e-4 of W_in at 3.76e-7 s against
# (w dt)^2 / 8 = 2.79e-4, 3.96 times less at half the step (records every 1.9e-6 s: 2.98e-4, and 14.05
# times less at 1e-7 s).
set -euo pipefail
state=$1; out=$2; root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"; rm -f "$out"/e1.* "$out"/e2.*
run() { bash "$root/scripts/wave.sh" --state "$state" --packing fcc --S_q 0 --sigma 1e5 --vtk-dt 0 --energy-dt 1e-5 --dt "$1" --out "$2" | grep "^wave"; }
run auto "$out/e1"
dt1=$(awk '$1 == "dt" { print $2 }' "$out/e1.wave.txt"); f=$(awk '$1 == "f" { print $2 }' "$out/e1.wave.txt")
dt2=$(awk -v d="$dt1" 'BEGIN { printf "%.6g", d / 2 }')
run "$dt2" "$out/e2"
b1=$(tail -1 "$out/e1.energy.txt" | awk '{ print $1 }'); b2=$(tail -1 "$out/e2.energy.txt" | awk '{ print $1 }')
rm -f "$out"/e1.energy_*.dump "$out"/e2.energy_*.dump  # 25 MB each; the balances are in e*.energy.csv
awk -v b1="$b1" -v b2="$b2" -v dt="$dt1" -v f="$f" 'BEGIN {
  ref = (2 * 3.141592653589793 * f * dt)^2 / 8
  printf "largest |balance| / W_in: %.4g at dt = %s s (reference (w dt)^2/8 = %.4g, ratio %.3f), %.4g at dt/2 (ratio %.2f, dt^2: 4)\n",
         b1, dt, ref, b1 / ref, b2, b1 / b2
  ok = b1 / ref >= 0.5 && b1 / ref <= 2 && b1 / b2 >= 3 && b1 / b2 <= 5
  if (!ok) print "FAIL: the energy balance does not follow velocity Verlet'"'"'s (w dt)^2 error"
  exit !ok }'
