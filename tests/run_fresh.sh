#!/usr/bin/env bash
# run_fresh.sh BUILD OUT SCRIPT [ARGS...]: a driver run into an empty output folder (a fixture: the
# drivers keep what they find, so a fixture starts from nothing): removes OUT, then runs
# scripts/SCRIPT --out OUT ARGS with the tests' build.
set -euo pipefail
build=$1; out=$2; script=$3; shift 3
root=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/$script" --out "$out" "$@"
