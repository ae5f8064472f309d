#!/usr/bin/env bash
# fcc_resume.sh BUILD WORK FCC_DIR: a preparation folder with one state interrupted (its planned inputs
# and no manifest, as a killed run leaves it) is completed by rerunning the driver: the finished state is
# kept, the interrupted one made again, and it equals the first one to every digit of its summary.
set -euo pipefail
build=$1; work=$2; fcc=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
cp "$fcc"/fcc_Sq0_sigma1e5.* "$fcc"/fcc_Sq0_sigma1e6.* "$work"/
mv "$work/fcc_Sq0_sigma1e6.manifest.toml" "$work/fcc_Sq0_sigma1e6.inputs.toml"
rm "$work/fcc_Sq0_sigma1e6.summary.csv"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/prepare-fcc.sh" --out "$work" --S_q 0 --sigma '1e5 1e6' --layers-z 40 > "$work/rerun.txt"
grep -q "kept   $work/fcc_Sq0_sigma1e5" "$work/rerun.txt"
grep -q "made   $work/fcc_Sq0_sigma1e6" "$work/rerun.txt"
"$here/../compare_summaries.sh" "$fcc/fcc_Sq0_sigma1e6.summary.csv" "$work/fcc_Sq0_sigma1e6.summary.csv" 0
