#!/usr/bin/env bash
# Benchmark (not a test): wall time of one random-packing path at the paper's scale (35,201 spheres,
# cloud -> 1 kPa -> 0.1 ... 10 MPa), measured, with where the time goes: per stage the servo updates,
# time steps, LIGGGHTS loop time and its split (pair forces, neighbour lists, communication; from the
# runs that print it: the servo's relaxations run with `post no`), and the
# particle-steps per second. The path is scripts/prepare-random.sh itself, so an interrupted benchmark
# resumes (the stages already saved are kept and their times come from their logs).
# Measure MPI scaling only when nothing else runs on the machine.
#   bench/preparation_cost.sh [--np 1] [--packing rdp] [--n 35201] [--out DIR] [--report-only]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../scripts/lib.sh"
np=1; packing=rdp; n=35201; out=""; report_only=0
while [ $# -gt 0 ]; do
  case $1 in
    --np) np=$2; shift ;; --packing) packing=$2; shift ;; --n) n=$2; shift ;; --out) out=$2; shift ;;
    --report-only) report_only=1 ;;
    -h|--help) sed -n 2,8p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift
done
out=${out:-$BUILD/bench/preparation_${packing}_n${n}_np${np}}
mkdir -p "$out"
if [ "$report_only" = 0 ]; then
  t0=$(date +%s)
  "$ROOT/scripts/prepare-random.sh" --packing "$packing" --n "$n" --np "$np" --out "$out" | tee -a "$out/prepare.txt"
  echo "wall $(( $(date +%s) - t0 )) s this invocation" >> "$out/prepare.txt"
fi

# Per stage, from the LIGGGHTS logs (they hold every run of the stage, resumed or not).
echo
echo "$packing path, $n spheres, $np rank(s), $(date -u +%F) ($out):"
printf "%-24s %8s %10s %10s %8s %7s %7s %12s\n" stage updates steps loop_s pair_% neigh_% comm_% particle-st/s
for log in $(ls -tr "$out"/*.log 2>/dev/null); do
  case $log in *.screen) continue ;; esac
  stage=$(basename "$log" .log)
  awk -v stage="$stage" -v n="$n" '
    /^servo update/ { u = $3 + 0 }
    /^Loop time/ { t += $4; s += $9; last = $4 }
    /^Pair  time/ { p += $5; tp += last } /^Neigh time/ { nb += $5 } /^Comm  time/ { c += $5 }
    END { if (t > 0) printf "%-24s %8d %10d %10.1f %8.1f %7.1f %7.1f %12.4g\n", stage, u, s, t, 100 * p / tp, 100 * nb / tp, 100 * c / tp, n * s / t }' "$log"
done
cat "$out"/*.log | awk '/^Loop time/ { t += $4 } END { printf "LIGGGHTS loop time of the path: %.0f s = %.2f h\n", t, t / 3600 }'
grep -h "stage took" "$out/prepare.txt" 2>/dev/null | awk '{ s += $3 } END { if (NR) printf "wall time of the stages run here (scripts included): %d s = %.2f h over %d stages\n", s, s / 3600, NR }'
