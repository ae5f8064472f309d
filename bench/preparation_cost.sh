#!/usr/bin/env bash
# Benchmark (not a test): wall time of one random-packing path at the paper's scale (35,201 spheres,
# cloud -> 1 kPa -> 0.1 ... 10 MPa), measured, with where the time goes: per stage the servo updates,
# time steps, LIGGGHTS loop time and its split (pair forces, neighbour lists, communication; from the
# runs that print it: the servo's relaxations run with `post no`), and the
# particle-steps per second (bench-figures path-cost). The path is scripts/prepare-random.sh itself,
# so an interrupted benchmark resumes (the stages already saved are kept and their times come from their logs).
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
  start=$(date +%s.%N)
  "$ROOT/scripts/prepare-random.sh" --packing "$packing" --n "$n" --np "$np" --out "$out" | tee -a "$out/prepare.txt"
  printf 'start %s\nend %s\n' "$start" "$(date +%s.%N)" > "$out/invocation.clock"
fi

# Per stage, from the LIGGGHTS logs (they hold every run of the stage, resumed or not), in the order
# they were written (bench-figures path-cost).
echo
echo "$packing path, $n spheres, $np rank(s), $(date -u +%F) ($out):"
logs=()
for log in $(ls -tr "$out"/*.log 2>/dev/null); do logs+=("$log"); done
[ ${#logs[@]} -gt 0 ] || die "$out: no stage logs (the path has not run)"
clock=(); [ "$report_only" = 1 ] || clock=(--clock "$out/invocation.clock")
"$BUILD/bench-figures" path-cost --logs "${logs[@]}" --spheres "$n" --prepare-txt "$out/prepare.txt" "${clock[@]}"
