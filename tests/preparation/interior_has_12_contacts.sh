#!/usr/bin/env bash
# interior_has_12_contacts.sh SUMMARY.csv: every sphere of the FCC lattice off the walls has its 12
# contacts (packing-state's fraction_12_interior is exactly 1).
set -euo pipefail
f=$("$(dirname "$0")/../csv_value.sh" "$1" fraction_12_interior)
echo "fraction of interior spheres with 12 contacts: $f"
[ "$f" = 1 ]
