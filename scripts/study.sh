#!/usr/bin/env bash
# The study in one command: prepares the states (FCC, RDP, RLP x S_q x sigma'), sends an S-wave through
# each, postprocesses them and writes DIR/report.md (tables and figures: e, C_N, V_S by three methods,
# G0, n, cut-off frequency, against the analytical model). Finished parts are kept: rerun to resume.
#   scripts/study.sh [--out study] [--packings "fcc rdp rlp"] [--S_q "0 0.5e-6 1e-6"]
#                    [--sigma "1e5 2e5 3e5 5e5 1e6 1e7"] [--layers-z 200] [--n 35201] [--np 1] [--dt S|auto]
#                    [--vtk-dt S|auto|0]
# Paper scale by default (hours: see README); --layers-z / --n make smaller samples.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
out=study; packings="fcc rdp rlp"; roughness="0 0.5e-6 1e-6"; stresses="1e5 2e5 3e5 5e5 1e6 1e7"; layers=200; n=35201
np=1; dt=auto; vtk_dt=auto
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2 ;; --packings) packings=$2 ;; --S_q) roughness=$2 ;; --sigma) stresses=$2 ;; --layers-z) layers=$2 ;;
    --n) n=$2 ;; --np) np=$2 ;; --dt) dt=$2 ;; --vtk-dt) vtk_dt=$2 ;;
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
  shift 2 || die "option $1 needs a value"
done
for p in $packings; do case $p in fcc|rdp|rlp) ;; *) die "--packings: unknown packing '$p' (fcc, rdp, rlp)" ;; esac; done
for s in $roughness $stresses; do is_number "$s" || die "'$s' is not a number"; done
[[ $np =~ ^[0-9]+$ ]] && [ "$np" -ge 1 ] || die "--np must be a positive integer, got '$np'"
mkdir -p "$out/states" "$out/waves"
results="$out/results.csv"
echo "packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz" > "$results.tmp"
total=0; for p in $packings; do for q in $roughness; do for s in $stresses; do total=$((total + 1)); done; done; done
count=0; started=$(date +%s)

for p in $packings; do
  for q in $roughness; do
    if [ "$p" = fcc ]; then
      bash "$ROOT/scripts/prepare-fcc.sh" --out "$out/states/fcc" --S_q "$q" --sigma "$stresses" --layers-z "$layers" --np "$np" | sed 's/^/  /'
      state_of() { echo "$out/states/fcc/fcc_Sq${q}_sigma$1"; }
      kind=fcc; size=$layers
    else
      bash "$ROOT/scripts/prepare-random.sh" --packing "$p" --n "$n" --S_q "$q" --sigma "$stresses" --out "$out/states/${p}_Sq$q" --np "$np" | sed 's/^/  /'
      state_of() { echo "$out/states/${p}_Sq$q/${p}_sigma$1"; }
      kind=random; size=0
    fi
    for s in $stresses; do
      count=$((count + 1))
      state=$(state_of "$s"); wave="$out/waves/${p}_Sq${q}_sigma$s"
      echo "[$count/$total] $p S_q = $q m, sigma' = $s Pa ($(( $(date +%s) - started )) s elapsed)"
      bash "$ROOT/scripts/wave.sh" --state "$state" --packing "$kind" --S_q "$q" --sigma "$s" --out "$wave" --np "$np" --dt "$dt" \
        --vtk-dt "$vtk_dt" | sed 's/^/  /'
      cutoff=$(awk -F, 'NR == 2 && $5 == "ok" { print $1 }' "$wave.cutoff.csv")
      echo "$p,$q,$s,$size,$(csv_value "$state.summary.csv" void_ratio),$(csv_value "$state.summary.csv" C_N),$(velocity_of "$wave" p-p),$(velocity_of "$wave" dl-dt),$(velocity_of "$wave" xcorr),$cutoff" >> "$results.tmp"
    done
  done
done
mv "$results.tmp" "$results"
"$BUILD/g0-table" --results "$results" --out "$out/g0"
# contact forces at the lowest stress (paper Fig. 9: 100 kPa), smooth states of each packing
lowest=${stresses%% *}; first_q=${roughness%% *}; force_states=(); labels=()
for p in $packings; do
  if [ "$p" = fcc ]; then force_states+=("$out/states/fcc/fcc_Sq${first_q}_sigma$lowest"); else force_states+=("$out/states/${p}_Sq$first_q/${p}_sigma$lowest"); fi
  labels+=("$p")
done
"$BUILD/force-distribution" --states "$(IFS=,; echo "${force_states[*]}")" --labels "$(IFS=,; echo "${labels[*]}")" --out "$out/forces" > "$out/forces.txt"
bash "$ROOT/scripts/study-report.sh" "$out" "$packings" "$roughness" "$stresses"
echo "study: $(( $(date +%s) - started )) s; report $out/report.md"
