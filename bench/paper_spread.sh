#!/usr/bin/env bash
# Benchmark (not a test): the spread of V_S between realisations of a paper-scale random packing. A
# preparation change (time step, servo) makes another realisation, so its effect on V_S can only be
# judged against this spread (issue 13's 0.2 %). Each seed is studies/paper.toml restricted to one
# packing, one S_q and one stress (--packings/--S_q/--sigma/--seed of scripts/study.sh), so the sample
# is the paper's: 35,201 spheres, aspect 10, the same path of stresses up to sigma'. The paper's own
# seed (15485863) is the paper-scale run itself and is not repeated unless listed.
# Each seed's results.csv is OUT/seed_S/results.csv; `realisation-spread` prints the mean, the standard
# deviation between seeds and the standard error of every V_S column (with the paper run's results.csv
# given by --with, it joins the spread).
#   bench/paper_spread.sh [--packing rdp] [--S_q 0] [--sigma 1e5] [--seeds "67867967 86028121"]
#                         [--with docs/paper/records-v2/results.csv] [--np 2] [--out runs/paper-spread]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
packing=rdp; S_q=0; sigma=1e5; seeds="67867967 86028121"; np=2; out=$ROOT/runs/paper-spread; with=()
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case $1 in
    --packing) packing=$2 ;; --S_q) S_q=$2 ;; --sigma) sigma=$2 ;; --seeds) seeds=$2 ;; --np) np=$2 ;;
    --out) out=$2 ;; --with) with=("$2") ;;
    *) die "unknown option $1 (see the header of $0)" ;;
  esac
  shift 2
done
mkdir -p "$out"
tables=("${with[@]}")
for seed in $seeds; do
  echo "== $packing S_q = $S_q m, sigma' = $sigma Pa, seed $seed ($(date +%T))"
  child bash "$ROOT/scripts/study.sh" "$ROOT/studies/paper.toml" --packings "$packing" --S_q "$S_q" --sigma "$sigma" \
    --seed "$seed" --np "$np" --out "$out/seed_$seed" 2>&1 | sed -u 's/^/  /'
  [ "${PIPESTATUS[0]}" -eq 0 ] || die "seed $seed failed (see $out/seed_$seed)"
  tables+=("$out/seed_$seed/results.csv")
done
"$BUILD/realisation-spread" --packing "$packing" --S_q "$S_q" --sigma "$sigma" "${tables[@]}"
