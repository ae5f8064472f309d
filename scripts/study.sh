#!/usr/bin/env bash
# A study in one command: checks the study file, prepares its states (packings x S_q x sigma'), sends the
# wave through each, postprocesses them and writes DIR/report.md (tables and figures: e, C_N, V_S by
# three methods, G0, n, cut-off frequency, against the analytical model). The study file is the whole
# input (studies/paper.toml is the paper's); DIR/study.toml records the effective study, so a folder holds
# one study only. Finished parts made from the same inputs are kept: rerun to resume.
#   scripts/study.sh [STUDY.toml] [--out study] [--np 1] [--jobs 1] [--replace]
#                    [--packings "fcc rdp rlp"] [--S_q "0 0.5e-6 1e-6"] [--sigma "1e5 ... 1e7"]
#                    [--layers-z N] [--n N] [--seed S] [--dt S|auto] [--vtk-dt S|auto|0]
#                    [--set SECTION.KEY=VALUE ...]
# The flags after --replace override the study file's keys (samples.packings, particles.roughness,
# stress.mean, the z entry of samples.fcc_layers, samples.random_particles, samples.random_seed,
# wave.time_step, wave.vtk_interval); --set any key, VALUE written as in the study file
# (--set 'law.tangential_form="total"'). Without STUDY.toml: studies/paper.toml (paper scale: hours, see README).
# --jobs J runs up to J preparation paths at once (each with its waves, each LIGGGHTS run on --np
# ranks: J x NP cores); a path that starts from a shared start waits for that state, and each path's
# states and waves are those it makes alone. Lines are prefixed with their path.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
study=$ROOT/studies/paper.toml; out=study; np=1; jobs=1; replace=(); overrides=()
if [ $# -gt 0 ] && [[ $1 != -* ]]; then study=$1; shift; fi
while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    --replace) replace=(--replace); shift; continue ;;
  esac
  [ $# -ge 2 ] || die "option $1 needs a value (see --help)"
  case $1 in
    --out) out=$2 ;; --np) np=$2 ;; --jobs) jobs=$2 ;;
    --packings|--S_q|--sigma|--layers-z|--n|--seed|--dt|--vtk-dt|--set) overrides+=("$1" "$2") ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2
done
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
[[ $jobs =~ ^[0-9]+$ ]] && [ "$jobs" -ge 1 ] || die "--jobs must be a positive integer, got '$jobs'"
safe_path --out "$out"
# the effective study (file + overrides) becomes $out/study.toml; a folder of another study is refused
"$BUILD/study-plan" check "$study" --out "$out" "${overrides[@]}" || exit 2
effective=$out/study.toml
"$BUILD/study-plan" check "$effective"
echo "study started $(date +%T)"
# wave.figures = false: the waves without their own PNGs (not an input of their simulations)
figures=$("$BUILD/study-plan" get "$effective" wave.figures) || exit 2
wave_figures=(); if [ "$figures" = false ]; then wave_figures=(--no-figures); fi

# one job of study-plan's list: a preparation path, or a wave through one of its states
run_job() {
  local step packing S_q folder start number total sigma f kind direction state wave
  eval "$1"   # step, packing, S_q, folder, start | number, total, sigma, f, kind, direction, state, wave
  if [ "$step" = prepare ] && [ "$packing" = fcc ]; then
    child bash "$ROOT/scripts/prepare-fcc.sh" --study "$effective" --out "$folder" --S_q "$S_q" --np "$np" "${replace[@]}" | sed -u 's/^/  /'
  elif [ "$step" = prepare ]; then
    local shared=(); [ -n "$start" ] && shared=(--start "$start")
    child bash "$ROOT/scripts/prepare-random.sh" --study "$effective" --packing "$packing" --S_q "$S_q" --out "$folder" --np "$np" "${shared[@]}" "${replace[@]}" | sed -u 's/^/  /'
  else
    echo "[$number/$total] $packing S_q = $S_q m, sigma' = $sigma Pa, $kind-wave, f = $f Hz ($(date +%T))"
    child bash "$ROOT/scripts/wave.sh" --study "$effective" --state "$state" --out "$wave" --f "$f" --direction "$direction" --np "$np" "${wave_figures[@]}" "${replace[@]}" | sed -u 's/^/  /'
  fi
}

# the study's work in the order study-plan lists it: each preparation (step=prepare) followed by the
# waves through its states, so a long study has finished records early
mapfile -t all_jobs < <("$BUILD/study-plan" jobs "$effective" --out "$out" --kind run)
[ "${#all_jobs[@]}" -gt 0 ] || die "study-plan listed no jobs for $effective"
if [ "$jobs" -eq 1 ]; then
  for job in "${all_jobs[@]}"; do run_job "$job" || exit 1; done
else
  # paths: a preparation line and the waves after it. A path with a shared start (start=...) waits, in
  # its lane, until the state it starts from is finished (its manifest), and fails if the path that
  # makes it ends without it. Order: the paths whose start others share, the paths of their own, the
  # paths that start from a shared state, the lattice's (the shortest) last: the shared state is made
  # early, the long paths go first, and the short ones fill the cores at the end.
  start_of() { local step packing S_q folder start; eval "$1"; printf '%s' "$start"; }
  folder_of() { local step packing S_q folder start; eval "$1"; printf '%s' "$folder"; }
  paths=()
  for job in "${all_jobs[@]}"; do
    if [[ $job == step=prepare* ]]; then paths+=("$job"); else paths[${#paths[@]}-1]+=$'\n'$job; fi
  done
  declare -A shares=()   # folder of a path whose 1 kPa start others start from
  for p in "${paths[@]}"; do
    s=$(start_of "$(head -n 1 <<< "$p")"); [ -z "$s" ] || shares[$(dirname "$s")]=1
  done
  makers=(); own=(); sharing=(); lattice=()
  for p in "${paths[@]}"; do
    first=$(head -n 1 <<< "$p")
    if [[ $first == "step=prepare packing=fcc "* ]]; then lattice+=("$p")
    elif [ -n "$(start_of "$first")" ]; then sharing+=("$p")
    elif [ -n "${shares[$(folder_of "$first")]:-}" ]; then makers+=("$p")
    else own+=("$p"); fi
  done
  paths=("${makers[@]}" "${own[@]}" "${sharing[@]}" "${lattice[@]}")
  declare -A index_of=()  # a path's folder -> its index in that order
  for i in "${!paths[@]}"; do index_of[$(folder_of "$(head -n 1 <<< "${paths[$i]}")")]=$i; done
  echo "study: ${#paths[@]} path(s), up to $jobs at once"
  run_path() {
    local job start maker
    start=$(start_of "$(head -n 1 <<< "$1")")
    if [ -n "$start" ] && [ ! -f "$start.manifest.toml" ]; then
      maker=${index_of[$(dirname "$start")]}
      echo "waiting for the shared start $start"
      while [ ! -f "$start.manifest.toml" ]; do
        if [ -f "$status/$maker" ] && [ ! -f "$start.manifest.toml" ]; then
          echo "study.sh: the path that makes the shared start $start ended without it" >&2; return 1
        fi
        sleep 2
      done
    fi
    while IFS= read -r job; do run_job "$job" || return 1; done <<< "$1"
  }
  # each path writes its status (0 or 1) to a file: a path killed before it finished leaves none
  status=$(mktemp -d); trap 'rm -rf "$status"' EXIT
  names=(); failed=()
  for i in "${!paths[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    eval "$(head -n 1 <<< "${paths[$i]}")"   # the path's packing and S_q, for its lines
    names+=("$packing S_q=$S_q")
    ( code=0; run_path "${paths[$i]}" || code=1; echo "$code" > "$status/$i" ) 2>&1 | sed -u "s/^/[${names[$i]}] /" &
  done
  wait
  for i in "${!paths[@]}"; do [ "$(cat "$status/$i" 2>/dev/null)" = 0 ] || failed+=("${names[$i]}"); done
  if [ "${#failed[@]}" -gt 0 ]; then
    printf 'study.sh: path %s failed (its lines above); the finished paths are kept: rerun to resume\n' "${failed[@]}" >&2
    exit 1
  fi
fi

bash "$ROOT/scripts/study-postprocess.sh" "$out"
echo "study finished $(date +%T); report $out/report.md"
