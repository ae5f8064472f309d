#!/usr/bin/env bash
# velocity_of.sh RUN.velocity.csv METHOD: the velocity of METHOD (p-p, dl-dt, xcorr); fails without an answer.
set -euo pipefail
source "$(dirname "$0")/../../scripts/lib.sh"
v=$(velocity_of "${1%.velocity.csv}" "$2")
[ -n "$v" ] || { echo "$1: $2 has no answer: $(awk -F, -v m="$2" '$1 == m { print $6 }' "$1")" >&2; exit 1; }
echo "$v"
