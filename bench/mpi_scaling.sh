#!/usr/bin/env bash
# 1 against 2 MPI ranks (LIGGGHTS' own domain decomposition) on one wave run of a saved state (a
# benchmark, not a test; run it when nothing else runs). Each rank count is repeated; medians of
# LIGGGHTS' loop time and of the wall time of the whole run are printed with their ratio.
#   bench/mpi_scaling.sh --state PREFIX --packing fcc|random --S_q M --sigma PA --out DIR [--repeats 3] [--t-end S]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
state=; packing=; S_q=; sigma=; out=; repeats=3; t_end=
while [ $# -gt 0 ]; do
  case $1 in
    --state) state=$2 ;; --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --out) out=$2 ;;
    --repeats) repeats=$2 ;; --t-end) t_end=$2 ;;
    -h|--help) sed -n 2,6p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
for v in state packing S_q sigma out; do [ -n "${!v}" ] || die "--$v is required"; done
mkdir -p "$out"
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
for np in 1 2; do
  : > "$out/loop_np$np.txt"; : > "$out/wall_np$np.txt"
  for r in $(seq "$repeats"); do
    run="$out/np${np}_$r"; rm -f "$run".*
    t0=$(date +%s.%N)
    bash "$ROOT/scripts/wave.sh" --state "$state" --packing "$packing" --S_q "$S_q" --sigma "$sigma" --np "$np" --vtk-dt 0 --out "$run" > /dev/null
    t1=$(date +%s.%N)
    awk '/^Loop time of/ { s += $4 } END { print s }' "$run.log" >> "$out/loop_np$np.txt"
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }' >> "$out/wall_np$np.txt"
  done
done
l1=$(median < "$out/loop_np1.txt"); l2=$(median < "$out/loop_np2.txt"); w1=$(median < "$out/wall_np1.txt"); w2=$(median < "$out/wall_np2.txt")
spheres=$(awk 'NR == 4 { print $1 }' "$state.atoms.dump")
echo "$spheres spheres, $repeats repeats: loop time median 1 rank $l1 s, 2 ranks $l2 s: speed-up $(awk -v a="$l1" -v b="$l2" 'BEGIN { printf "%.2f", a / b }')"
echo "  wall time of the whole run (planning, critical step, postprocessing): 1 rank $w1 s, 2 ranks $w2 s: speed-up $(awk -v a="$w1" -v b="$w2" 'BEGIN { printf "%.2f", a / b }')"
echo "  V_S,P-P 1 rank $(awk -F, '$1 == "p-p" { print $2 }' "$out/np1_1.velocity.csv"), 2 ranks $(awk -F, '$1 == "p-p" { print $2 }' "$out/np2_1.velocity.csv") m/s"
