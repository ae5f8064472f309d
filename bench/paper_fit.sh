#!/usr/bin/env bash
# Benchmark (not a test): a paper-fit candidate (issue 13: the smallest samples whose V_S stay within
# 1 % of the paper-scale run for every packing, S_q and stress, over several seeds, the whole study in
# under 15 minutes on 2 cores) against the paper-scale run. For each seed the study is run whole into
# OUT/seed_S (time-stamped in OUT/seed_S.log; rerun to resume), its wall time printed; then fit-compare
# puts every V_S,P-P and V_S,dL/dt against the reference results.csv: per state the mean and the worst
# over the seeds, the worst per packing and overall against 1 % (OUT/fit.csv).
#   bench/paper_fit.sh [--study studies/paper.toml] [--reference docs/paper/records-v3/results.csv]
#                      [--seeds "15485863 67867967 86028121"] [--np 2] [--out runs/paper-fit]
#                      [-- STUDY.SH OPTIONS, the candidate's sizes: e.g. --n 3410 --layers-z 100]
# (there is no studies/paper-fit.toml yet: no candidate has been within 1 % everywhere; docs/paper/runs.md)
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
study=$ROOT/studies/paper.toml; reference=$ROOT/docs/paper/records-v3/results.csv
seeds="15485863 67867967 86028121"; np=2; out=$ROOT/runs/paper-fit; extra=()
while [ $# -gt 0 ]; do
  [ "$1" = -- ] && { shift; extra=("$@"); break; }
  [ $# -ge 2 ] || die "option $1 needs a value (see bench/paper_fit.sh's header)"
  case $1 in
    --study) study=$2 ;; --reference) reference=$2 ;; --seeds) seeds=$2 ;; --np) np=$2 ;; --out) out=$2 ;;
    *) die "unknown option $1 (see bench/paper_fit.sh's header)" ;;
  esac
  shift 2
done
[ -f "$study" ] || die "--study $study: no such study file"
[ -f "$reference" ] || die "--reference $reference: no such results.csv"
mkdir -p "$out"
trials=()
for seed in $seeds; do
  dir=$out/seed_$seed
  echo "$(date -u +%FT%TZ) paper_fit.sh: study.sh $study --out $dir --np $np --seed $seed ${extra[*]} (commit $(git -C "$ROOT" rev-parse --short HEAD))" >> "$dir.log"
  SECONDS=0
  if ! bash "$ROOT/scripts/study.sh" "$study" --out "$dir" --np "$np" --seed "$seed" "${extra[@]}" 2>&1 |
    stamp >> "$dir.log"; then
    die "the study of seed $seed failed, see $dir.log"
  fi
  echo "seed $seed: the whole study in $SECONDS s of wall time (a resumed study: this session's part only)"
  trials+=("$dir/results.csv")
done
"$BUILD/fit-compare" --reference "$reference" --trials "${trials[@]}" --out "$out/fit"
