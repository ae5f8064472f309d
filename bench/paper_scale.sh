#!/usr/bin/env bash
# Benchmark (not a test): the paper whole at paper scale, studies/paper.toml with 2 ranks (FCC, RDP,
# RLP x S_q 0, 0.5, 1 um x six stresses, 35,201-sphere random samples; hours). It is scripts/study.sh
# itself, so rerunning resumes: the parts already made from the same inputs are kept. Every line of
# the driver's output goes to OUT.log with the time and the machine's load beside it (a part that ran
# beside other work shows a load above the ranks'), so each part's wall time can be read back.
#   bench/paper_scale.sh [--out runs/paper-scale] [--np 2] [-- STUDY.SH OPTIONS]
# Options after -- go to study.sh (e.g. -- --packings rdp --S_q 0: one part of the run, for a before/after
# comparison from the same 1 kPa state copied into OUT).
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
out=$ROOT/runs/paper-scale; np=2; extra=()
while [ $# -gt 0 ]; do
  [ "$1" = -- ] && { shift; extra=("$@"); break; }
  [ $# -ge 2 ] || die "option $1 needs a value"
  case $1 in
    --out) out=$2 ;; --np) np=$2 ;;
    *) die "unknown option $1 (bench/paper_scale.sh [--out DIR] [--np N] [-- STUDY.SH OPTIONS])" ;;
  esac
  shift 2
done
mkdir -p "$(dirname "$out")"
echo "$(date -u +%FT%TZ) paper_scale.sh: study.sh studies/paper.toml --out $out --np $np ${extra[*]} (commit $(git -C "$ROOT" rev-parse --short HEAD))" >> "$out.log"
child bash "$ROOT/scripts/study.sh" "$ROOT/studies/paper.toml" --out "$out" --np "$np" "${extra[@]}" 2>&1 | stamp | tee -a "$out.log"
exit "${PIPESTATUS[0]}"
