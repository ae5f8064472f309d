#!/usr/bin/env bash
# random_resume.sh BUILD WORK RLP_DIR: a random path with its last stage interrupted (planned inputs,
# no manifest) is resumed by rerunning the driver: the earlier stages are kept and the last one is made
# again from the saved restart file, so it equals the uninterrupted one exactly.
set -euo pipefail
build=$1; work=$2; rlp=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
rm -rf "$work"; cp -r "$rlp" "$work"
mv "$work/rlp_sigma1e5.manifest.toml" "$work/rlp_sigma1e5.inputs.toml"
rm "$work/rlp_sigma1e5.summary.csv"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/prepare-random.sh" --packing rlp --n 500 --sigma 1e5 --out "$work" > "$work/rerun.txt"
grep -q "kept $work/rlp_sigma1e3" "$work/rerun.txt"
"$here/../compare_summaries.sh" "$rlp/rlp_sigma1e5.summary.csv" "$work/rlp_sigma1e5.summary.csv" 0
