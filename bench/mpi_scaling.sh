#!/usr/bin/env bash
# 1 against 2 MPI ranks (LIGGGHTS' own domain decomposition) on one wave run of a saved state (a
# benchmark, not a test; run it when nothing else runs). Each rank count is repeated; medians of
# LIGGGHTS' loop time and of the wall time of the whole run are printed with their ratio
# (bench-figures scaling, from each run's log and clock file).
#   bench/mpi_scaling.sh --state PREFIX --packing fcc|random --S_q M --sigma PA --out DIR [--repeats 3]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
state=; packing=; S_q=; sigma=; out=; repeats=3
while [ $# -gt 0 ]; do
  case $1 in
    --state) state=$2 ;; --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --out) out=$2 ;;
    --repeats) repeats=$2 ;;
    -h|--help) sed -n 2,6p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
for v in state packing S_q sigma out; do [ -n "${!v}" ] || die "--$v is required"; done
mkdir -p "$out"
for np in 1 2; do
  for r in $(seq "$repeats"); do
    run="$out/np${np}_$r"; rm -f "$run".*
    start=$(date +%s.%N)
    bash "$ROOT/scripts/wave.sh" --state "$state" --packing "$packing" --S_q "$S_q" --sigma "$sigma" --np "$np" --vtk-dt 0 --out "$run" > /dev/null
    printf 'start %s\nend %s\n' "$start" "$(date +%s.%N)" > "$run.clock"
  done
done
"$BUILD/bench-figures" scaling --dir "$out" --repeats "$repeats" --state "$state"
