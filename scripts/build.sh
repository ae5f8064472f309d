#!/usr/bin/env bash
# Configures and builds liggghts-rough in build/ (Release). Installs missing Debian packages first.
# The build's output goes to build/build.log (shown on failure).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
mkdir -p "$root/build"
log=$root/build/build.log
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build "$root/build" -j "$(nproc)" >> "$log" 2>&1 || { tail -40 "$log"; exit 1; }
