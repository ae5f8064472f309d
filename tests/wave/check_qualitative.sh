#!/usr/bin/env bash
# check_qualitative.sh STUDY_DIR [N]: the paper's qualitative results on the FCC part of a study
# (scripts/study.sh with S_q 0 and 1e-6, sigma' 1e5, 2e5 and 1e6), from its g0.csv:
#   1. V_S (P-P) falls with S_q at every stress;
#   2. the relative fall is larger at 0.1 MPa than at 1 MPa;
#   3. the local exponent n (0.1 -> 0.2 MPa) is larger for rough than for smooth contacts;
#   4. the cut-off frequency falls with S_q at 0.1 MPa.
# N selects one of them (all without N).
set -euo pipefail
awk -F, -v only="${2:-0}" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["packing"] == "fcc" { key = $c["S_q"] + 0 "_" $c["sigma"] + 0; V[key] = $c["V_pp"]; n[key] = $c["n_local"]; f[key] = $c["cutoff_kHz"] }
  END {
    bad = 0
    split("100000 200000 1000000", s, " ")
    for (i = 1; i <= 3 && (only == 0 || only == 1); i++) {
      sm = V["0_" s[i]]; ro = V["1e-06_" s[i]]
      printf "1. sigma %7d Pa: V_S smooth %.2f, rough %.2f m/s: %s\n", s[i], sm, ro, (ro < sm ? "falls" : "DOES NOT FALL"); if (!(ro < sm)) bad = 1
    }
    low = 1 - V["1e-06_100000"] / V["0_100000"]; high = 1 - V["1e-06_1000000"] / V["0_1000000"]
    if (only == 0 || only == 2) printf "2. relative fall %.2f %% at 0.1 MPa, %.2f %% at 1 MPa: %s\n", 100 * low, 100 * high, (low > high ? "larger at low stress" : "NOT LARGER"); if ((only == 0 || only == 2) && !(low > high)) bad = 1
    if (only == 0 || only == 3) printf "3. n (0.1 -> 0.2 MPa) smooth %.3f, rough %.3f: %s\n", n["0_200000"], n["1e-06_200000"], (n["1e-06_200000"] > n["0_200000"] ? "larger for rough" : "NOT LARGER"); if ((only == 0 || only == 3) && !(n["1e-06_200000"] > n["0_200000"])) bad = 1
    if (only == 0 || only == 4) printf "4. cut-off at 0.1 MPa smooth %s kHz, rough %s kHz: %s\n", f["0_100000"], f["1e-06_100000"], (f["1e-06_100000"] != "" && f["0_100000"] != "" && f["1e-06_100000"] < f["0_100000"] ? "falls" : "DOES NOT FALL"); if ((only == 0 || only == 4) && !(f["1e-06_100000"] != "" && f["1e-06_100000"] + 0 < f["0_100000"] + 0)) bad = 1
    exit bad
  }' "$1/g0.csv"
