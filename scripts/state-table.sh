#!/usr/bin/env bash
# Collects the saved states of a folder (PREFIX.summary.csv of packing-state, with their manifests) into
# one CSV and a Markdown table like the paper's Tables 1-2: void ratio e and mean coordination number
# C_N (rattlers included, and without them) against sigma' and S_q (the C++ tool state-table).
#   scripts/state-table.sh DIR    -> DIR/states.csv and DIR/states.md (also printed)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
[ $# -eq 1 ] || die "usage: state-table.sh DIR"
"$BUILD/state-table" "$1"
