#!/usr/bin/env bash
# Benchmark (not a test): cost of the random-packing preparation at the paper's scale (35,201 spheres).
# Times the first servo updates of an RDP cloud (decks/prepare_random.liggghts) with 1 and with 2 MPI
# ranks, prints particle-steps per second and the 2-rank speed-up, and estimates the wall time of one RDP
# path from the steps a small path needed (the log of a prepare-random.sh folder, scaled by the sample
# length ratio, since each servo update must span a few wave transits). Measure MPI scaling only when
# nothing else runs on the machine.
#   bench/preparation_cost.sh [BUILD_DIR] [SMALL_PATH_DIR] [UPDATES]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
small=${2:-}
updates=${3:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
rate() {  # rate NP: particle-steps per second over the timed updates
  local np=$1 cmd=("$build/liggghts-rough")
  [ "$np" -gt 1 ] && cmd=(mpirun --allow-run-as-root --oversubscribe -np "$np" "$build/liggghts-rough")
  local t0=$(date +%s.%N)
  "${cmd[@]}" -in "$here/../decks/prepare_random.liggghts" -var deckdir "$here/../decks" -var n_particles 35201 \
     -var state bench$np -var max_chunks "$updates" -var progress_every 1000 -log bench$np.log > /dev/null 2>&1 || true
  local t1=$(date +%s.%N)
  local steps=$(grep -E "^ +[0-9]+ +35201 " bench$np.log | tail -1 | awk '{ print $1 }')
  awk -v s="$steps" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4g", 35201 * s / (b - a) }'
}
r1=$(rate 1); r2=$(rate 2)
echo "random preparation, 35,201 spheres, first $updates servo updates (cloud), $(date -u +%F):"
echo "  1 rank : $r1 particle-steps/s"
echo "  2 ranks: $r2 particle-steps/s   speed-up $(awk -v a="$r1" -v b="$r2" 'BEGIN { printf "%.2f", b / a }')"
if [ -n "$small" ]; then
  n_small=$(grep -h "^[^,]*,[0-9]" "$small"/*_sigma1e3.summary.csv | head -1 | cut -d, -f2)
  steps=$(cat "$small"/*.log | grep -E "^Loop time" | awk '{ s += $9 } END { print s }')
  scale=$(awk -v n="$n_small" 'BEGIN { printf "%.4g", (35201 / n)^(1/3) }')
  awk -v s="$steps" -v k="$scale" -v r1="$r1" -v r2="$r2" 'BEGIN {
    total = s * k; printf "  small path: %d steps in all stages; length ratio %.3g -> about %.3g steps at paper scale\n", s, k, total
    printf "  estimated RDP path: %.2g h serial, %.2g h with 2 ranks (assumes steps scale with the sample length)\n",
           total * 35201 / r1 / 3600, total * 35201 / r2 / 3600 }'
fi
