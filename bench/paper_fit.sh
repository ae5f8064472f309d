#!/usr/bin/env bash
# Benchmark (not a test): a paper-fit candidate (issue 13: the smallest samples whose V_S stay within
# 1 % of the paper-scale run for every packing, S_q and stress, over several seeds, the whole study in
# under 15 minutes on 2 cores) against the paper-scale run. For each seed the study is run whole into
# OUT/seed_S (time-stamped in OUT/seed_S.log; rerun to resume), its wall time printed; then fit-compare
# puts every V_S,P-P and V_S,dL/dt against the reference results.csv: per state the mean and the worst
# over the seeds, the worst mean and the worst seed per packing and overall against 1 % (OUT/fit.csv),
# each mean with its standard error (the seeds' spread and the reference realisations'), and which
# misses of 1 % the seeds run resolve (by more than two standard errors) and which they do not.
# --reference may list several paper-scale results.csv: the first (the whole run) names the states,
# and a state that further realisations (other seeds) share is referenced to their mean.
# The lattice does not depend on the seed: the later seeds start with a copy of the first seed's FCC
# states and waves, which the driver keeps only because their manifests name the same inputs (it
# remakes any that do not).
#   bench/paper_fit.sh [--study studies/paper-fit.toml] [--reference "docs/paper/records-v5/results.csv docs/paper/spread/rlp*_seed_*_np2/results.csv"]
#                      [--seeds "15485863 67867967 86028121"] [--np 2] [--out runs/paper-fit]
#                      [-- STUDY.SH OPTIONS, another candidate's sizes: e.g. --n 3410 --layers-z 100]
# (docs/paper/fit.md: the candidates measured and why studies/paper-fit.toml has its sizes)
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
# the paper-scale run, then the further paper-scale realisations of RLP S_q = 0 (the path whose
# realisations differ by 1 %: docs/paper/fit.md) and of the rough RLP paths (docs/paper/README.md),
# each with every stress, made by the same code
study=$ROOT/studies/paper-fit.toml
reference="$ROOT/docs/paper/records-v5/results.csv $(printf "$ROOT/docs/paper/spread/rlp_seed_%s_np2/results.csv " 86028121 67867967 104395301)$(printf "$ROOT/docs/paper/spread/rlp_rough_seed_%s_np2/results.csv " 86028121 67867967)"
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
references=($reference)
for r in "${references[@]}"; do [ -f "$r" ] || die "--reference $r: no such results.csv"; done
mkdir -p "$out"
trials=(); first=
for seed in $seeds; do
  dir=$out/seed_$seed
  if [ -n "$first" ] && [ -d "$first/states/fcc" ] && [ ! -e "$dir" ]; then
    "$BUILD/study-plan" check "$study" --out "$dir" --seed "$seed" "${extra[@]}" > /dev/null
    mkdir -p "$dir/states" "$dir/waves"
    cp -a "$first/states/fcc" "$dir/states/"
    find "$first/waves" -maxdepth 1 -name 'fcc_*' -exec cp -a -t "$dir/waves/" {} +
  fi
  first=${first:-$dir}
  echo "$(date -u +%FT%TZ) paper_fit.sh: study.sh $study --out $dir --np $np --seed $seed ${extra[*]} (commit $(git -C "$ROOT" rev-parse --short HEAD))" >> "$dir.log"
  SECONDS=0
  if ! bash "$ROOT/scripts/study.sh" "$study" --out "$dir" --np "$np" --seed "$seed" "${extra[@]}" 2>&1 |
    stamp >> "$dir.log"; then
    die "the study of seed $seed failed, see $dir.log"
  fi
  echo "seed $seed: the whole study in $SECONDS s of wall time (a resumed study: this session's part only)"
  trials+=("$dir/results.csv")
done
# only the packings the candidate studies (a candidate of some packings is not held to the others),
# as its effective study has them (study.sh's --packings included)
packings=$("$BUILD/study-plan" get "$first/study.toml" samples.packings)
"$BUILD/fit-compare" --reference "${references[@]}" --trials "${trials[@]}" --packings $packings --out "$out/fit"
