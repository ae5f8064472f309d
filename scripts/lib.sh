# Shared helpers of the driver scripts (sourced). ROOT, BUILD and DECKS point into the checkout.
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${LIGGGHTS_ROUGH_BUILD:-$ROOT/build}
DECKS=$ROOT/decks

die() { echo "$(basename "$0"): $*" >&2; exit 2; }

# run_liggghts NP LOG DECK [-var ...]: serial for NP = 1, otherwise mpirun with LIGGGHTS' own domain
# decomposition. Output goes to LOG.screen; on failure the LIGGGHTS error is shown and the script stops.
run_liggghts() {
  local np=$1 log=$2 deck=$3; shift 3
  local cmd=("$BUILD/liggghts-rough" -in "$deck" -log "$log" -echo none -var deckdir "$DECKS" "$@")
  if [ "$np" -gt 1 ]; then
    cmd=(mpirun --allow-run-as-root --oversubscribe -np "$np" "${cmd[@]}")
  fi
  if ! "${cmd[@]}" > "$log.screen" 2>&1; then
    echo "LIGGGHTS failed ($deck), see $log:" >&2
    grep -E "ERROR" "$log.screen" "$log" 2>/dev/null | head -3 >&2 || tail -5 "$log.screen" >&2
    exit 1
  fi
}

# is_number VALUE: a finite decimal or exponent number
is_number() { [[ $1 =~ ^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$ ]]; }
