#!/usr/bin/env bash
# Copies the small records of the finished parts of a paper-scale run (bench/paper_scale.sh) into a
# folder laid out as the run's own (states/<packing>_Sq<S_q>/, waves/), so that they can be committed
# while the run goes on and scripts/study-postprocess.sh DIR --records makes the report from them: per
# state its summary and manifest, per wave its velocities, cut-off, manifest and wave description (a few
# kB each), the contact forces of the states of the paper's Fig. 9 (the smooth states at the lowest
# stress, about 1 MB each), and the traces the paper's Figs. 5-7 draw, at plot resolution (tens to
# hundreds of kB per wave). The states and the full traces stay in runs/ (tens of MB each). A part
# counts as finished when its manifest exists (the drivers write it last). times.md: where the wall time
# went (run-times).
#   bench/paper_records.sh [--run runs/paper-scale] [--to docs/paper/records]
# (the first run, with the wave-side settings before issue 13's speed-ups, is in docs/paper/records and
# the second in docs/paper/records-v2, both in their first, flat layout: states/STATE.PACKING.SqS_q.*)
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
run=$ROOT/runs/paper-scale; to=$ROOT/docs/paper/records
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "usage: bench/paper_records.sh [--run DIR] [--to DIR]"
  case $1 in --run) run=$2 ;; --to) to=$2 ;; *) die "usage: bench/paper_records.sh [--run DIR] [--to DIR]" ;; esac
  shift 2
done
[ -f "$run/study.toml" ] || die "--run $run: no study.toml (not a study folder)"
mkdir -p "$to"
eval "$("$BUILD/study-plan" jobs "$run/study.toml" --out "$run" --kind forces)"   # states, labels
IFS=, read -r -a forces_states <<< "$states"
copy() {   # copy RUN_PREFIX SUFFIX...: RUN_PREFIX.SUFFIX to the same place under $to
  local prefix=$1 suffix; shift
  local dest=$to/${prefix#"$run"/}
  # a part already on record is only ever refreshed from the same result (its manifest, byte for byte)
  if [ -f "$dest.manifest.toml" ] && ! cmp -s "$prefix.manifest.toml" "$dest.manifest.toml"; then
    die "$dest.manifest.toml: the records hold this part from another result than $prefix (manifests differ); not overwritten (remove the part from the records to replace it)"
  fi
  mkdir -p "$(dirname "$dest")"
  for suffix in "$@"; do cp "$prefix.$suffix" "$dest.$suffix"; done
}
# every finished state, those no wave goes through included (a random path's 1 kPa start, RDP's
# frictionless one): the state table (Tables 1-2) lists every state of a path
for manifest in "$run"/states/*/*.manifest.toml; do
  state=${manifest%.manifest.toml}
  [ -f "$state.summary.csv" ] || continue
  copy "$state" summary.csv manifest.toml
  for s in "${forces_states[@]}"; do [ "$s" = "$state" ] && copy "$state" forces.csv; done
done
while IFS= read -r -u 3 job; do
  eval "$job"   # packing, S_q, sigma, state, wave
  if [ -f "$wave.manifest.toml" ]; then copy "$wave" velocity.csv cutoff.csv manifest.toml wave.txt; fi
done 3< <("$BUILD/study-plan" jobs "$run/study.toml" --out "$run" --kind wave)
# the wave records the paper's figures use (Figs. 5-7), at plot resolution, so that the figures can
# be drawn from the records when the run's traces are gone (paper-figures --keep)
"$BUILD/paper-figures" --study "$run/study.toml" --dir "$run" --keep "$to/waves" | tail -1
# a records folder holds one study: a run of a part of it (study.sh --packings/--S_q) adds to it
if [ -f "$to/study.toml" ] && ! cmp -s "$run/study.toml" "$to/study.toml"; then
  echo "paper_records.sh: $to holds another study's records; the run's study ($run/study.toml) is kept as $to/study.$(basename "$run").toml" >&2
  cp "$run/study.toml" "$to/study.$(basename "$run").toml"
else
  cp "$run/study.toml" "$to/study.toml"
fi
if [ -f "$run.log" ]; then cp "$run.log" "$to/$(basename "$run").log"; fi   # the driver's time-stamped output
"$BUILD/run-times" --study "$run/study.toml" --dir "$run" --out "$to/times.$(basename "$run")" > /dev/null
# what the folder is, so that it is not taken for a run (scripts/study-postprocess.sh without --records)
printf '%s\n' "# Records of a paper-scale run" "" \
  "The small records of \`$run\` (bench/paper_records.sh), not the run itself: the traces of the paper's" \
  "Figs. 5-7 are kept at plot resolution. The report is made by \`scripts/study-postprocess.sh DIR --records\`." \
  > "$to/records.md"
echo "records of $(find "$to/waves" -name '*.manifest.toml' | wc -l) finished waves in $to"
