#!/usr/bin/env bash
# Benchmark (not a test): V_S's stress exponents on random packings (docs/anisotropic_stress.md). Runs
# studies/anisotropic-stress.toml (2,000-sphere RDP, S_q 0 and 1 um, p' 0.1 and 0.4 MPa, sigma_x = 0.7
# sigma_y = 0.7 sigma_z; S-waves along z polarised in x and y, and P) and the same study isotropic
# (--set stress.ratios=[1, 1]), whose paths share the 1 kPa start. wave-directions fits V_S,zp =
# C sigma_z^a sigma_p^b sigma_o^c over both: the isotropic states alone give n = a + b + c (their x-y
# difference, in the table, is the realisation's own), the anisotropic ones n and b - c, the two
# together a, b and c apart. The known result for sands (Roesler 1979, Stokoe et al. 1985): a = b, c = 0.
#   bench/anisotropic_exponents.sh [--np 2] [--out runs/anisotropic-exponents]
set -euo pipefail
source "$(dirname "$0")/../scripts/lib.sh"
source "$ROOT/bench/compare_studies.sh"
compare_options "$ROOT/runs/anisotropic-exponents" "bench/anisotropic_exponents.sh [--np N] [--out DIR]" "$@"
compare_run anisotropic "studies/anisotropic-stress.toml" "$ROOT/studies/anisotropic-stress.toml"
compare_run isotropic "studies/anisotropic-stress.toml, isotropic" "$ROOT/studies/anisotropic-stress.toml" --set 'stress.ratios=[1, 1]'
echo "== the isotropic states alone (n; their x-y difference is the realisation's)"
"$BUILD/wave-directions" --dir "$out/isotropic"
echo "== the anisotropic states alone (n and b - c)"
"$BUILD/wave-directions" --dir "$out/anisotropic"
echo "== both: a, b and c"
"$BUILD/wave-directions" --dir "$out/anisotropic" --dir "$out/isotropic" --out "$out/exponents"
cat "$out/exponents.md"
