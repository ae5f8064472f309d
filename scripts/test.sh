#!/usr/bin/env bash
# The whole default test suite (README quick start; .ci/run calls this): installs what is missing,
# builds, runs every CTest test not labelled `study`. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
cd "$root/build"
ctest -j "$(nproc)" --output-on-failure -LE '^study$' "$@"
