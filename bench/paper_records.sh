#!/usr/bin/env bash
# Copies the small records of the finished parts of the paper-scale run (bench/paper_scale.sh) into
# docs/paper/records/ so that they can be committed while the run goes on: per state its summary and
# manifest, per wave its velocities, cut-off, manifest and wave description (a few kB each; the
# states and wave records themselves stay in runs/, tens of MB each). A part counts as finished when
# its manifest exists (the drivers write it last). times.md: where the wall time went (run-times).
#   bench/paper_records.sh [--run runs/paper-scale] [--to docs/paper/records]
# (the first run, with the wave-side settings before issue 13's speed-ups, is in docs/paper/records; the
# second, with them, in docs/paper/records-v2)
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
run=$ROOT/runs/paper-scale; to=$ROOT/docs/paper/records
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "usage: bench/paper_records.sh [--run DIR] [--to DIR]"
  case $1 in --run) run=$2 ;; --to) to=$2 ;; *) die "usage: bench/paper_records.sh [--run DIR] [--to DIR]" ;; esac
  shift 2
done
mkdir -p "$to/states" "$to/waves"
cp "$run/study.toml" "$to/study.toml"
while IFS= read -r -u 3 job; do
  eval "$job"   # packing, S_q, sigma, state, wave
  if [ -f "$state.manifest.toml" ]; then
    for s in summary.csv manifest.toml; do cp "$state.$s" "$to/states/$(basename "$state").$packing.Sq$S_q.$s"; done
  fi
  if [ -f "$wave.manifest.toml" ]; then
    for s in velocity.csv cutoff.csv manifest.toml wave.txt; do cp "$wave.$s" "$to/waves/$(basename "$wave").$s"; done
  fi
done 3< <("$BUILD/study-plan" jobs "$run/study.toml" --out "$run" --kind wave)
cp "$run.log" "$to/paper-scale.log"
"$BUILD/run-times" --study "$run/study.toml" --dir "$run" --out "$to/times" > /dev/null
echo "records of $(ls "$to/waves" | grep -c 'manifest.toml$') finished waves in $to"
