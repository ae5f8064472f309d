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
build=$(cd "${1:-$here/../build}" && pwd)   # absolute: the benchmark runs in a scratch folder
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
  # The cloud has no contacts, so its rate flatters; the rate with a contact network comes from the small
  # path's own LIGGGHTS timings (cost per particle-step does not depend on N), the speed-up from above.
  n_small=$(sed -n 2p "$small"/*_sigma1e3.summary.csv | cut -d, -f2)
  read -r steps seconds < <(cat "$small"/*.log | awk '/^Loop time/ { t += $4; s += $9 } END { print s, t }')
  scale=$(awk -v n="$n_small" 'BEGIN { printf "%.4g", (35201 / n)^(1/3) }')
  awk -v s="$steps" -v t="$seconds" -v n="$n_small" -v k="$scale" -v r1="$r1" -v r2="$r2" 'BEGIN {
    rate = n * s / t; total = s * k
    printf "  small path (%d spheres): %d steps, %.0f s: %.3g particle-steps/s with contacts\n", n, s, t, rate
    printf "  length ratio %.3g -> about %.3g steps at paper scale (assumes steps scale with the sample length)\n", k, total
    printf "  estimated RDP path: %.2g h serial, %.2g h with 2 ranks (speed-up of the cloud measurement)\n",
           total * 35201 / rate / 3600, total * 35201 / rate / (r2 / r1) / 3600 }'
fi
