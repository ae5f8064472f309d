#!/usr/bin/env bash
# One wave run through a saved state: the planner writes the run's manifest (study-plan wave: the state's
# digest and the wave parameters; the state's material, S_q, sigma' and packing come from its manifest),
# wave-plan its numbers (time step from the state's critical step, line, simulated time, VTK interval),
# decks/wave.liggghts runs it, then the postprocessors (wave-velocity, wave-spectrum, vtk-series).
# A run made from the same inputs is kept (its V_S and spectrum drawn again from its records by the current
# postprocessors); one made from other inputs is refused with the differences (--replace makes it again);
# --out may not be the state.
#   scripts/wave.sh --state PREFIX --out PREFIX [--study FILE] [--direction x|z] [--dt S|auto] [--np 1]
#                   [--f HZ] [--A M] [--pulse cosine|hann] [--cycles N] [--vtk-dt S|auto|0] [--mu X]
#                   [--reseat-max-time S] [--reseat-quiet X] [--reseat-step half_critical|wave|damping]
#                   [--reseat-damping-time S] [--reseat-relax-time S | --reseat-relax-transits N]
#                   [--reseat-relax-damping-time S]
#                   [--energy-dt S]
#                   [--no-figures] [--replace]
# Wave parameters default to the study file's (default: studies/paper.toml). --packing, --S_q and
# --sigma are accepted for old scripts and checked against the state.
# --energy-dt records velocities and contacts at full precision every S seconds and runs wave-energy (the
# energy balance: kinetic + elastic energy - work of the transmitter, docs/energy_balance.md).
# Random states were saved on primitive walls: they are first re-seated on the wave deck's mesh walls
# (--reseat-max-time seconds of damped relaxation, default 2e-3 for random, 0 for FCC, whose restart
# carries its meshes; --reseat-quiet X ends it once the kinetic energy is below X of the pulse's work;
# --reseat-step: in steps of half the critical step, of the wave's own (wave), or, damping, in the first rule's smaller ones;
# --reseat-damping-time: its time constant tau, default 2e-5 s; --reseat-relax-time S first relaxes the
# slow modes for S seconds, or for N transits L / V of the state's analytic V, at the milder
# --reseat-relax-damping-time, default 1e-4 s).
# --no-figures (the study's wave.figures = false): the records and V_S without the wave's own PNGs,
# and none of an earlier run's left beside them.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
state=; out=; np=1; plan_args=(); figures=yes
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n 2,28p "$0"; exit 0 ;;
    --replace) plan_args+=(--replace); shift; continue ;;
    --no-figures) figures=no; shift; continue ;;
  esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --state) state=$2 ;; --out) out=$2 ;; --np) np=$2 ;;
    --study|--packing|--S_q|--sigma|--direction|--dt|--f|--A|--pulse|--cycles|--vtk-dt|--mu|--reseat-max-time|--reseat-quiet|--reseat-step|--reseat-damping-time|--reseat-relax-time|--reseat-relax-transits|--reseat-relax-damping-time|--energy-dt) plan_args+=("$1" "$2") ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[ -n "$state" ] || die "--state is required (see --help)"
[ -n "$out" ] || die "--out is required (see --help)"
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
safe_path --state "$state"; safe_path --out "$out"
[ -f "$state.restart" ] || die "--state: no saved state $state.restart (prepare it first)"
decision=$("$BUILD/study-plan" wave --state "$state" --out "$out" "${plan_args[@]}") || exit 2

# the numbers drawn from the run's records: V_S by the three methods, then the spectrum (its gain needs
# the P-P transit); a method without an answer (exit 3) is recorded in the CSV files, not a failure
postprocess() {
  local plots=()
  if [ "$figures" = no ]; then
    plots=(--no-plot)
    rm -f "$out".{signals,line,spacetime,spectrum,snapshots}.png
  fi
  "$BUILD/wave-velocity" --run "$out" "${plots[@]}" "$@" || [ $? -eq 3 ] || return 1
  "$BUILD/wave-spectrum" --run "$out" "${plots[@]}" "$@" || [ $? -eq 3 ] || return 1
}

# A kept run keeps its simulation (the manifest: the same inputs), not its numbers: the manifest records
# the inputs, not the postprocessors' rules, so these are drawn again from the records, and a rule
# changed since (a picking rule, say) reaches a resumed study; its figures are redrawn only if they moved,
# or if they are asked for and a run without figures (--no-figures) left none.
if [ "$decision" = keep ]; then
  stored=$(mktemp -d); trap 'rm -rf "$stored"' EXIT
  for product in velocity cutoff; do
    [ -f "$out.$product.csv" ] && cp "$out.$product.csv" "$stored/$product.csv"
  done
  # figures asked for and none there (a run made with --no-figures): drawn in the same pass; figures
  # there: drawn again below only if the numbers moved
  missing=no; [ "$figures" = yes ] && [ ! -f "$out.signals.png" ] && missing=yes
  first=(); [ "$figures" = yes ] && [ "$missing" = no ] && first=(--no-plot)
  postprocess "${first[@]}" > /dev/null ||
    die "$out: kept, but its records no longer give V_S (see above); remake it with --replace"
  if ! cmp -s "$stored/velocity.csv" "$out.velocity.csv" || ! cmp -s "$stored/cutoff.csv" "$out.cutoff.csv"; then
    [ ${#first[@]} -eq 0 ] || postprocess > /dev/null
    echo "kept   $out (its simulation; V_S or the cut-off frequency drawn again by the current postprocessors are not the stored ones, which they replace)"
  elif [ "$missing" = yes ]; then
    echo "kept   $out (its simulation; its figures drawn from its records)"
  else
    echo "kept   $out"
  fi
  exit 0
fi

"$BUILD/critical-timestep" --state "$state" --csv "$out.critical.csv" > /dev/null || die "cannot compute the critical time step of $state"
summary=$("$BUILD/wave-plan" --inputs "$out.inputs.toml" --critical "$out.critical.csv" --include "$out.plan.liggghts") ||
  die "cannot plan the wave run for $state"
echo "wave   $out: $summary"
run_liggghts "$np" "$out.log" "$DECKS/wave.liggghts" -var state "$state" -var out "$out" -var plan "$out.plan.liggghts"
# the energy balance also of a run the stability guard stopped (that is where it grows)
if [ -f "$out.energy_atoms.dump" ]; then
  "$BUILD/wave-energy" --run "$out" > "$out.energy.txt" || { [ -f "$out.unstable.txt" ] || die "wave-energy failed on $out"; }
  sed -n 2,3p "$out.energy.txt" 2>/dev/null | sed 's/^/wave   /'
fi
if [ -f "$out.unstable.txt" ]; then
  echo "wave.sh: $out stopped: $(cat "$out.unstable.txt")" >&2
  exit 3
fi
compgen -G "${out}_*.vtu" > /dev/null && "$BUILD/vtk-series" --run "$out" > /dev/null
postprocess
# the wavefront for the report, rendered by VTK (on a virtual display when there is none)
if [ -f "$out.pvd" ] && [ "$figures" = yes ]; then with_display "$BUILD/wave-snapshots" --run "$out" > /dev/null || die "wave-snapshots failed on $out"; fi
"$BUILD/study-plan" finish --result "$out"
