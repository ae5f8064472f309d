#!/usr/bin/env bash
# csv_value.sh FILE.csv COLUMN: that column of the first data row, found by name (fails without it).
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
v=$(csv_value "$1" "$2")
[ -n "$v" ] || { echo "$1: no value in column '$2'" >&2; exit 1; }
echo "$v"
