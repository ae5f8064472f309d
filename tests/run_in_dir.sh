#!/usr/bin/env bash
# run_in_dir.sh DIR COMMAND...: run COMMAND inside DIR (created if needed), so each test's files stay apart.
set -euo pipefail
dir=$1; shift
mkdir -p "$dir" && cd "$dir" && exec "$@"
