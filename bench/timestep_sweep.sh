#!/usr/bin/env bash
# Speed against accuracy of the wave time step (a benchmark, not a test): one saved state, the paper's
# S-wave at a series of time steps from 1e-9 s up to and beyond the critical step (critical-timestep),
# all in one invocation on this machine. For each step: wall time, particle-steps, V_S by P-P and dL/dt,
# their error against the finest step, the received signal's RMS and largest difference from the finest
# step's (wave-signal-difference), the largest kinetic energy [J] (the deck's stability guard stops a
# run at 2 times the wall's work, README), LIGGGHTS' loop time, whether the run was stopped as unstable,
# and the energy drift: the largest |kinetic + elastic - work of the transmitter| as a fraction of the
# wave's energy (wave-energy), from a second run at the same step with the energy record every
# --energy-dt s (0: none), so that the record's output does not enter the timed run. The balance's
# excursion oscillates at twice the pulse frequency (period 2.5e-5 s at 20 kHz), so records every 1e-5 s
# caught its peaks only by chance (40-layer FCC: 0.98e-3 of the wave's energy at dt = 7e-7 s and 0.97e-3
# at 1e-6 s, against 1.1e-3 and 2.0e-3 from (omega dt)^2 / 8); hence records every 2e-6 s.
# Writes OUT/sweep.csv and OUT/sweep.png (error against wall time); the figures of each step are
# bench-figures sweep-row's, from the run's log, clock and records.
#   bench/timestep_sweep.sh --state PREFIX --packing fcc|random --S_q M --sigma PA --out DIR
#                           [--steps "1e-9 2e-9 ... 2e-6"] [--label TEXT] [--energy-dt 2e-6]
#   bench/timestep_sweep.sh --out DIR --report-only [--label TEXT]   (table and chart again from DIR/sweep.raw)
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
state=; packing=; S_q=; sigma=; out=; label=; energy_dt=2e-6; report_only=0
steps="1e-9 2e-9 5e-9 1e-8 2e-8 5e-8 1e-7 2e-7 4e-7 7e-7 1e-6 1.4e-6 2e-6 4e-6"
while [ $# -gt 0 ]; do
  case $1 in
    --state) state=$2 ;; --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --out) out=$2 ;;
    --steps) steps=$2 ;; --label) label=$2 ;; --energy-dt) energy_dt=$2 ;;
    --report-only) report_only=1; shift; continue ;;
    -h|--help) sed -n 2,18p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
if [ "$report_only" = 1 ]; then
  [ -n "$out" ] && [ -f "$out/sweep.raw" ] && [ -f "$out/critical.csv" ] || die "--report-only needs --out DIR with sweep.raw and critical.csv"
  label=${label:-$(basename "$out")}
else
for v in state packing S_q sigma out; do [ -n "${!v}" ] || die "--$v is required"; done
label=${label:-$(basename "$state")}
mkdir -p "$out"
"$BUILD/critical-timestep" --state "$state" --S_q "$S_q" --csv "$out/critical.csv" | sed 's/^/  /'
echo "dt,dt_over_critical,wall_s,particle_steps,V_pp,V_dl,ke_max_J,status,loop_s,signal_rms_percent,signal_max_percent,energy_balance_percent" > "$out/sweep.raw"
finest=""
for dt in $steps; do
  run="$out/dt$dt"; rm -f "$run".*
  start=$(date +%s.%N); status=ok
  bash "$ROOT/scripts/wave.sh" --state "$state" --packing "$packing" --S_q "$S_q" --sigma "$sigma" --dt "$dt" --vtk-dt 0 \
    --out "$run" > "$run.txt" 2>&1 || status=$([ $? -eq 3 ] && echo unstable || echo failed)
  printf 'start %s\nend %s\n' "$start" "$(date +%s.%N)" > "$run.clock"
  # the received signal against the finest step's (wave-signal-difference: RMS and largest difference
  # relative to the reference peak)
  finest=${finest:-$run}
  [ "$status" = ok ] && "$BUILD/wave-signal-difference" --reference "$finest" --run "$run" > "$run.signal.txt" 2>&1 || true
  # energy drift: the same step again with the energy record (its dumps are large: only the balance is kept)
  if [ "$energy_dt" != 0 ]; then
    bash "$ROOT/scripts/wave.sh" --state "$state" --packing "$packing" --S_q "$S_q" --sigma "$sigma" --dt "$dt" --vtk-dt 0 \
      --energy-dt "$energy_dt" --out "$run.energy_run" > "$run.energy_run.txt" 2>&1 || true
    rm -f "$run".energy_run.energy_*.dump
  fi
  "$BUILD/bench-figures" sweep-row --run "$run" --dt "$dt" --critical "$out/critical.csv" --status "$status" \
    --signal "$run.signal.txt" --energy "$run.energy_run.energy.txt" >> "$out/sweep.raw"
  tail -1 "$out/sweep.raw" | sed 's/^/  /'
done
fi
dt_crit=$(csv_value "$out/critical.csv" dt_critical)
# errors against the finest step (first row); the energy drift beyond the finest step's balance
"$BUILD/bench-figures" sweep-table --raw "$out/sweep.raw" --out "$out/sweep.csv"
cat > "$out/sweep.gp" <<GP
set terminal pngcairo size 900,650 enhanced font 'sans,11'
set output '$out/sweep.png'
set datafile separator ','
set logscale xy
set format y '10^{%L}'
set grid
set xlabel 'wall time of the wave run [s] (this machine, one process)'
set ylabel 'difference from dt = 1e-9 s; energy drift [%]'
set title 'Time step: accuracy against cost, $label (critical step $dt_crit s)'
set key top right
plot '$out/sweep.csv' every ::2 using 3:(abs(\$13) > 1e-6 ? abs(\$13) : 1e-6):(sprintf('%s', stringcolumn(1))) with labels offset 0,1 notitle, \
     '' every ::2 using 3:(abs(\$13) > 1e-6 ? abs(\$13) : 1e-6) with linespoints pt 7 title 'V_S P-P', \
     '' every ::2 using 3:(abs(\$14) > 1e-6 ? abs(\$14) : 1e-6) with linespoints pt 5 title 'V_S dL/dt', \
     '' every ::2 using 3:(\$10 > 1e-6 ? \$10 : 1e-6) with linespoints pt 9 title 'received signal (RMS, % of peak)', \
     '' every ::2 using 3:(abs(\$15) > 1e-6 ? abs(\$15) : 1e-6) with linespoints pt 11 title 'energy drift beyond the finest step (% of the wave energy)', \
     0.2 with lines dt 2 lc rgb 'red' title '0.2 %'
GP
gnuplot "$out/sweep.gp" || echo "gnuplot failed: no chart" >&2
sed 's/,,/,-,/g; s/,,/,-,/g; s/,$/,-/' "$out/sweep.csv" | column -t -s,  # (column merges empty fields)
