#!/usr/bin/env bash
# A study in one command: checks the study file, prepares its states (packings x S_q x sigma'), sends the
# wave through each, postprocesses them and writes DIR/report.md (tables and figures: e, C_N, V_S by
# three methods, G0, n, cut-off frequency, against the analytical model). The study file is the whole
# input (studies/paper.toml is the paper's); DIR/study.toml records the effective study, so a folder holds
# one study only. Finished parts made from the same inputs are kept: rerun to resume.
#   scripts/study.sh [STUDY.toml] [--out study] [--np 1] [--replace]
#                    [--packings "fcc rdp rlp"] [--S_q "0 0.5e-6 1e-6"] [--sigma "1e5 ... 1e7"]
#                    [--layers-z N] [--n N] [--seed S] [--dt S|auto] [--vtk-dt S|auto|0]
#                    [--set SECTION.KEY=VALUE ...]
# The flags after --replace override the study file's keys (samples.packings, particles.roughness,
# stress.mean, the z entry of samples.fcc_layers, samples.random_particles, samples.random_seed,
# wave.time_step, wave.vtk_interval); --set any key, VALUE written as in the study file
# (--set 'law.tangential_form="total"'). Without STUDY.toml: studies/paper.toml (paper scale: hours, see README).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
study=$ROOT/studies/paper.toml; out=study; np=1; replace=(); overrides=()
if [ $# -gt 0 ] && [[ $1 != -* ]]; then study=$1; shift; fi
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    --replace) replace=(--replace); shift; continue ;;
  esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --out) out=$2 ;; --np) np=$2 ;;
    --packings|--S_q|--sigma|--layers-z|--n|--seed|--dt|--vtk-dt|--set) overrides+=("$1" "$2") ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
safe_path --out "$out"
# the effective study (file + overrides) becomes $out/study.toml; a folder of another study is refused
"$BUILD/study-plan" check "$study" --out "$out" "${overrides[@]}" || exit 2
effective=$out/study.toml
"$BUILD/study-plan" check "$effective"
echo "study started $(date +%T)"

# each preparation, then the waves through its states (study-plan jobs --kind run)
while IFS= read -r -u 3 job; do
  eval "$job"   # step, packing, S_q, folder, start | number, total, sigma, f, kind, direction, state, wave
  if [ "$step" = prepare ] && [ "$packing" = fcc ]; then
    child bash "$ROOT/scripts/prepare-fcc.sh" --study "$effective" --out "$folder" --S_q "$S_q" --np "$np" "${replace[@]}" | sed -u 's/^/  /'
  elif [ "$step" = prepare ]; then
    shared=(); [ -n "$start" ] && shared=(--start "$start")
    child bash "$ROOT/scripts/prepare-random.sh" --study "$effective" --packing "$packing" --S_q "$S_q" --out "$folder" --np "$np" "${shared[@]}" "${replace[@]}" | sed -u 's/^/  /'
  else
    echo "[$number/$total] $packing S_q = $S_q m, sigma' = $sigma Pa, $kind-wave, f = $f Hz ($(date +%T))"
    child bash "$ROOT/scripts/wave.sh" --study "$effective" --state "$state" --out "$wave" --f "$f" --direction "$direction" --np "$np" "${replace[@]}" | sed -u 's/^/  /'
  fi
  [ "${PIPESTATUS[0]}" -eq 0 ] || exit 1
done 3< <("$BUILD/study-plan" jobs "$effective" --out "$out" --kind run)

bash "$ROOT/scripts/study-postprocess.sh" "$out"
echo "study finished $(date +%T); report $out/report.md"
