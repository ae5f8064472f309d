#!/usr/bin/env bash
# check_random_roughness.sh STUDY_DIR PACKING: the paper's result for the random dense packing (Fig. 6b,
# Tables 1-2) on a study with S_q = 0 and 1e-6 at sigma' = 0.1 and 1 MPa (from its g0.csv):
#   V_S (P-P) falls with S_q at both stresses, and the relative fall is larger at 0.1 MPa than at 1 MPa.
set -euo pipefail
awk -F, -v p="$2" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["packing"] == p { V[$c["S_q"] + 0 "_" $c["sigma"] + 0] = $c["V_pp"] }
  END {
    bad = 0
    split("100000 1000000", s, " ")
    for (i = 1; i <= 2; i++) {
      sm = V["0_" s[i]]; ro = V["1e-06_" s[i]]
      if (sm == "" || ro == "") { printf "no V_S for %s at %d Pa\n", p, s[i]; exit 1 }
      printf "%s, sigma %7d Pa: V_S smooth %.2f, rough %.2f m/s: %s\n", p, s[i], sm, ro, (ro < sm ? "falls" : "DOES NOT FALL"); if (!(ro < sm)) bad = 1
    }
    low = 1 - V["1e-06_100000"] / V["0_100000"]; high = 1 - V["1e-06_1000000"] / V["0_1000000"]
    printf "relative fall %.2f %% at 0.1 MPa, %.2f %% at 1 MPa: %s\n", 100 * low, 100 * high, (low > high ? "larger at low stress" : "NOT LARGER"); if (!(low > high)) bad = 1
    exit bad
  }' "$1/g0.csv"
