#!/usr/bin/env bash
# check_qualitative.sh STUDY_DIR [N [PACKING [STRESSES]]]: the paper's qualitative results on one packing
# of a study (default FCC; scripts/study.sh with S_q 0 and 1e-6 at STRESSES, default "100000 200000
# 1000000"), from its g0.csv (checks 1 and 2 use the first and last stress; 3 and 4 are FCC's 0.1/0.2 MPa):
#   1. V_S (P-P) falls with S_q at every stress;
#   2. the relative fall is larger at 0.1 MPa than at 1 MPa;
#   3. the local exponent n (0.1 -> 0.2 MPa) is larger for rough than for smooth contacts;
#   4. the cut-off frequency falls with S_q at 0.1 MPa.
# N selects one of them (all without N).
set -euo pipefail
awk -F, -v only="${2:-0}" -v p="${3:-fcc}" -v stresses="${4:-100000 200000 1000000}" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["packing"] == p { key = $c["S_q"] + 0 "_" $c["sigma"] + 0; V[key] = $c["V_pp"]; n[key] = $c["n_local"]; f[key] = $c["cutoff_kHz"] }
  END {
    bad = 0
    ns = split(stresses, s, " ")
    for (i = 1; i <= ns && (only == 0 || only == 1); i++) {
      sm = V["0_" s[i]]; ro = V["1e-06_" s[i]]
      if (sm == "" || ro == "") { printf "no V_S for %s at %d Pa\n", p, s[i]; exit 1 }
      printf "1. %s, sigma %7d Pa: V_S smooth %.2f, rough %.2f m/s: %s\n", p, s[i], sm, ro, (ro < sm ? "falls" : "DOES NOT FALL"); if (!(ro < sm)) bad = 1
    }
    low = 1 - V["1e-06_" s[1]] / V["0_" s[1]]; high = 1 - V["1e-06_" s[ns]] / V["0_" s[ns]]
    if (only == 0 || only == 2) printf "2. relative fall %.2f %% at 0.1 MPa, %.2f %% at 1 MPa: %s\n", 100 * low, 100 * high, (low > high ? "larger at low stress" : "NOT LARGER"); if ((only == 0 || only == 2) && !(low > high)) bad = 1
    if (only == 0 || only == 3) printf "3. n (0.1 -> 0.2 MPa) smooth %.3f, rough %.3f: %s\n", n["0_200000"], n["1e-06_200000"], (n["1e-06_200000"] > n["0_200000"] ? "larger for rough" : "NOT LARGER"); if ((only == 0 || only == 3) && !(n["1e-06_200000"] > n["0_200000"])) bad = 1
    if (only == 0 || only == 4) printf "4. cut-off at 0.1 MPa smooth %s kHz, rough %s kHz: %s\n", f["0_100000"], f["1e-06_100000"], (f["1e-06_100000"] != "" && f["0_100000"] != "" && f["1e-06_100000"] < f["0_100000"] ? "falls" : "DOES NOT FALL"); if ((only == 0 || only == 4) && !(f["1e-06_100000"] != "" && f["1e-06_100000"] + 0 < f["0_100000"] + 0)) bad = 1
    exit bad
  }' "$1/g0.csv"
