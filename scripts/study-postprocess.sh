#!/usr/bin/env bash
# The postprocessing of a study folder (scripts/study.sh runs it after the last wave): results.csv, G0
# and its fits, the contact-force distribution (paper Fig. 9), the paper's figures, its Tables 1-2, its
# conclusions, a frequency sweep and the wave kinds when the study has them, and DIR/report.md.
#   scripts/study-postprocess.sh DIR [--records]
# --records: DIR holds a run's records only (bench/paper_records.sh: summaries, manifests, velocities,
# cut-offs and what figures were kept), not the run itself; the wave figures and the force distribution
# are drawn from the records there are, and what is not there is named in the report.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
out=${1:?usage: study-postprocess.sh DIR [--records]}
records=false
if [ $# -ge 2 ]; then
  [ "$2" = --records ] && [ $# -eq 2 ] || die "usage: study-postprocess.sh DIR [--records]"
  records=true
fi
effective=$out/study.toml
[ -f "$effective" ] || die "$out: no study.toml (not a study folder made by scripts/study.sh)"
if [ "$records" = false ] && [ -f "$out/records.md" ]; then
  die "$out is a folder of records (records.md: bench/paper_records.sh), not a run; its report is made with --records"
fi
"$BUILD/study-plan" check "$effective" > /dev/null

# the preparations' folders, for the state table
folders=()
while IFS= read -r -u 3 job; do
  eval "$job"   # step, packing, S_q, folder, start | number, total, sigma, f, kind, direction, state, wave
  [ "$step" = prepare ] && folders+=("$folder")
done 3< <("$BUILD/study-plan" jobs "$effective" --out "$out" --kind run)

"$BUILD/study-plan" collect "$effective" --out "$out"
"$BUILD/g0-table" --results "$out/results.csv" --study "$effective" --out "$out/g0"
# contact forces at the lowest stress (paper Fig. 9: 100 kPa), smooth states of each packing
eval "$("$BUILD/study-plan" jobs "$effective" --out "$out" --kind forces)"   # states, labels
if [ "$records" = true ]; then
  # only the states whose contact forces were kept
  IFS=, read -r -a all_states <<< "$states"; IFS=, read -r -a all_labels <<< "$labels"
  kept_states=(); kept_labels=(); not_kept=()
  for i in "${!all_states[@]}"; do
    if [ -f "${all_states[$i]}.forces.csv" ]; then
      kept_states+=("${all_states[$i]}"); kept_labels+=("${all_labels[$i]}")
    else
      not_kept+=("$(basename "${all_states[$i]}").forces.csv")
    fi
  done
  states=$(IFS=,; echo "${kept_states[*]:-}"); labels=$(IFS=,; echo "${kept_labels[*]:-}")
fi
rm -f "$out/forces.png" "$out/forces.csv" "$out/forces.fractions.csv"
if [ -n "$states" ]; then
  "$BUILD/force-distribution" --states "$states" --labels "$labels" --S_q "$("$BUILD/study-plan" get "$effective" particles.roughness)" \
    --out "$out/forces" > "$out/forces.txt"
else
  : > "$out/forces.txt"
fi
if [ "$records" = true ] && [ ${#not_kept[@]} -gt 0 ]; then
  echo "Not in this folder's records, so left out of the distribution: ${not_kept[*]}" >> "$out/forces.txt"
fi
# the paper's figures (Figs. 2, 3, 5-7), its Tables 1-2 over every state, and its conclusions held
# against this study
available=(); [ "$records" = true ] && available=(--available)
"$BUILD/paper-figures" --study "$effective" --dir "$out" "${available[@]}" > "$out/figures.txt"
"$BUILD/state-table" "${folders[@]}" --out "$out/states" > /dev/null
"$BUILD/study-conclusions" --dir "$out" > "$out/conclusions.txt"
# a frequency sweep (wave.frequency = [f1, f2, ...]): V_S and the gain factor against f (none: nothing)
"$BUILD/wave-sweep" --study "$effective" --dir "$out" > "$out/sweep.txt"
# waves of several kinds (wave.kind = ["S", "S_y", "P"]): a table and V_S's stress exponents (none: nothing)
"$BUILD/wave-directions" --dir "$out" > "$out/directions.txt"
bash "$ROOT/scripts/study-report.sh" "$out"
