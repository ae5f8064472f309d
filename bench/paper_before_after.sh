#!/usr/bin/env bash
# Benchmark (not a test): V_S of every wave of the second paper-scale run (the wave-side speed-ups of
# issue 13: random packings at dt_crit/2 and the re-seating in the state's largest stable step) against
# the first run's records, for the waves both have, with issue 13's limit of 0.2 % (velocity-compare).
# The states are the same: the S_q = 0 RDP path of both runs is identical to the digit (same servo
# trace), and FCC states are built, not prepared.
#   bench/paper_before_after.sh [--before docs/paper/records/waves] [--after runs/paper-scale2/waves]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
before=$ROOT/docs/paper/records/waves; after=$ROOT/runs/paper-scale2/waves
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "usage: bench/paper_before_after.sh [--before DIR] [--after DIR]"
  case $1 in --before) before=$2 ;; --after) after=$2 ;; *) die "unknown option $1" ;; esac
  shift 2
done
echo "wave | V_S,P-P after (before) change | V_S,dL/dt after (before) change | (long-wave) | within 0.2 %"
status=0
for f in "$before"/*.manifest.toml; do
  w=$(basename "$f" .manifest.toml)
  [ -f "$after/$w.manifest.toml" ] || continue
  "$BUILD/velocity-compare" --run "$after/$w" --reference "$before/$w" --tolerance 0.002 --row "$w" || status=1
done
exit $status
