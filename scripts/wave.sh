#!/usr/bin/env bash
# One wave run through a saved state: plans it (wave-plan: wall heights, line, simulated time from the
# state's stiffness), runs decks/wave.liggghts, then the postprocessors (wave-velocity, wave-spectrum,
# vtk-series). A run whose results exist is kept (resumable).
#   scripts/wave.sh --state PREFIX --packing fcc|random --S_q M --sigma PA --out PREFIX
#                   [--direction x|z] [--dt S|auto] [--np 1] [--f 2e4] [--A 1e-8] [--pulse cosine|hann]
#                   [--cycles 3] [--vtk-dt S|auto (0: none)] [--mu 0.2] [--reseat-steps N] [--energy-dt S (0: none)]
# --energy-dt records velocities and contacts at full precision every S seconds and runs wave-energy (the
# energy balance: kinetic + elastic energy - work of the transmitter, docs/energy_balance.md).
# Random states were saved on primitive walls: they are first re-seated on the wave deck's mesh walls
# (--reseat-steps damped steps, default 10000 for random, 0 for FCC, whose restart carries its meshes).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
state=; packing=; S_q=; sigma=; out=; direction=x; dt=auto; np=1; f=2e4; A=1e-8; pulse=cosine; cycles=3; vtk_dt=auto; mu=0.2; reseat=; energy_dt=0
while [ $# -gt 0 ]; do
  case $1 in
    --state) state=$2 ;; --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --out) out=$2 ;;
    --direction) direction=$2 ;; --dt) dt=$2 ;; --np) np=$2 ;; --f) f=$2 ;; --A) A=$2 ;; --pulse) pulse=$2 ;;
    --cycles) cycles=$2 ;; --vtk-dt) vtk_dt=$2 ;; --mu) mu=$2 ;; --reseat-steps) reseat=$2 ;; --energy-dt) energy_dt=$2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
for v in state packing S_q sigma out; do [ -n "${!v}" ] || die "--${v} is required (see --help)"; done
[ -f "$state.restart" ] || die "--state: no saved state $state.restart (prepare it first)"
for v in S_q sigma f A mu energy_dt; do is_number "${!v}" || die "--${v//_/-}: '${!v}' is not a number"; done
awk -v e="$energy_dt" 'BEGIN { exit !(e >= 0) }' || die "--energy-dt must be >= 0 s (0: no energy record), got $energy_dt"
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
[ -n "$reseat" ] || { [ "$packing" = random ] && reseat=10000 || reseat=0; }
[[ $reseat =~ ^[0-9]+$ ]] || die "--reseat-steps must be a non-negative integer, got '$reseat'"
# the state records the roughness it was prepared with; a wave with another S_q would start out of balance
state_S_q=$(awk '$1 == "S_q" { print $2 }' "$state.walls.txt" 2>/dev/null)
if [ -n "$state_S_q" ] && ! awk -v a="$state_S_q" -v b="$S_q" 'BEGIN { exit !(a == b) }'; then
  die "--S_q $S_q differs from the S_q = $state_S_q m the state $state was prepared with"
fi
if [ -f "$out.velocity.csv" ] && [ -f "$out.cutoff.csv" ]; then echo "kept   $out"; exit 0; fi

mkdir -p "$(dirname "$out")"
plan=$("$BUILD/wave-plan" --state "$state" --packing "$packing" --sigma "$sigma" --S_q "$S_q" --direction "$direction" \
       --f "$f" --pulse "$pulse" --cycles "$cycles") || die "cannot plan the wave run for $state"
eval "$plan"
# Time step: auto = the state's critical step of velocity Verlet (critical-timestep: 2/omega_max of its
# contact network) over the safety factor 4 (README, time step: V_S within 0.06 % of the 1e-9 s result
# at dt_crit/4 on the lattice; 0.2 % is reached near dt_crit/2).
"$BUILD/critical-timestep" --state "$state" --S_q "$S_q" --csv "$out.critical.csv" > /dev/null ||
  die "cannot compute the critical time step of $state"
dt_crit=$(awk -F, 'NR == 2 { print $6 }' "$out.critical.csv")
[ "$dt" = auto ] && dt=$(awk -v c="$dt_crit" 'BEGIN { printf "%.3g", c / 4 }')
is_number "$dt" || die "--dt: '$dt' is not a number (or auto)"
awk -v d="$dt" -v c="$dt_crit" 'BEGIN { exit !(d >= c) }' &&
  echo "wave.sh: WARNING: time step $dt s is not below the critical step $dt_crit s of this state (velocity Verlet is unstable)" >&2
# VTK snapshots: every 1e-5 s (5 per period of the paper's pulse), coarser for large samples so that a run
# writes at most about 150 MB of snapshots (binary .vtu: about 90 bytes per sphere).
spheres=$(awk 'NR == 4 { print $1 }' "$state.atoms.dump")
if [ "$vtk_dt" = auto ]; then
  vtk_dt=$(awk -v t="$t_end" -v n="$spheres" 'BEGIN { d = t * n * 90 / 1.5e8; printf "%.3g", (d > 1e-5 ? d : 1e-5) }')
fi
is_number "$vtk_dt" || die "--vtk-dt: '$vtk_dt' is not a number (or auto)"
rm -f "$out.unstable.txt"  # written by the deck only when its stability guard stops the run
echo "wave   $out: $direction-wave, V estimate $V_estimate m/s, $t_end s simulated in steps of $dt s"
run_liggghts "$np" "$out.log" "$DECKS/wave.liggghts" -var state "$state" -var out "$out" -var S_q "$S_q" \
  -var z_bottom "$z_bottom" -var z_top "$z_top" -var line_x "$line_x" -var line_y "$line_y" -var line_radius "$line_radius" \
  -var t_end "$t_end" -var V_estimate "$V_estimate" -var dt "$dt" -var direction "$direction" -var f "$f" -var A "$A" -var pulse "$pulse" \
  -var cycles "$cycles" -var vtk_dt "$vtk_dt" -var mu_wave "$mu" -var reseat_steps "$reseat" -var energy_dt "$energy_dt"
# the energy balance also of a run the stability guard stopped (that is where it grows)
if awk -v e="$energy_dt" 'BEGIN { exit !(e > 0) }'; then
  "$BUILD/wave-energy" --run "$out" > "$out.energy.txt" || { [ -f "$out.unstable.txt" ] || die "wave-energy failed on $out"; }
  sed -n 2,3p "$out.energy.txt" 2>/dev/null | sed 's/^/wave   /'
fi
if [ -f "$out.unstable.txt" ]; then
  echo "wave.sh: $out stopped: $(cat "$out.unstable.txt")" >&2
  exit 3
fi
[ "$vtk_dt" = 0 ] || "$BUILD/vtk-series" --run "$out" > /dev/null
# a method without an answer (exit 3) is recorded in the CSV files, not a failure of the run
"$BUILD/wave-velocity" --run "$out" || [ $? -eq 3 ]
"$BUILD/wave-spectrum" --run "$out" || [ $? -eq 3 ]
