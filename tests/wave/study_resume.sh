#!/usr/bin/env bash
# study_resume.sh BUILD STUDY EXPECTED STUDY_ARGS...: a second call of the study driver with the same
# study keeps every finished wave (EXPECTED of them) and makes nothing again.
set -euo pipefail
build=$1; study=$2; expected=$3; shift 3
root=$(cd "$(dirname "$0")/../.." && pwd)
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/study.sh" --out "$study" "$@" > "$study/rerun.txt"
kept=$(grep -c "kept   $study/waves" "$study/rerun.txt" || true)
echo "kept $kept of $expected waves"
[ "$kept" -eq "$expected" ] && ! grep -q "^  wave   " "$study/rerun.txt"
