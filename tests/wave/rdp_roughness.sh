#!/usr/bin/env bash
# rdp_roughness.sh BUILD DIR: the paper's conclusions on random packings of 2,000 spheres (RDP and RLP,
# S_q 0, 0.5 and 1 um, paths to 1 MPa and twelve waves through the study driver, minutes on 2 cores),
# held by study-conclusions (criteria in postproc/tools/study_conclusions.cpp). Measured on RDP: V_S
# 363.8 -> 280.7 m/s (-22.8 %) at 0.1 MPa and 542.2 -> 502.2 m/s (-7.4 %) at 1 MPa.
set -euo pipefail
build=$1; dir=$2
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
rm -rf "$dir"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/study.sh" --out "$dir" --packings "rdp rlp" --S_q '0 5e-7 1e-6' --sigma '1e5 1e6' --n 2000 --vtk-dt 0
"$build/study-conclusions" --dir "$dir" --expect pp_within_3_percent,vs_falls_with_roughness,g0_fall_fades,cutoff_falls,cutoff_difference_fades,n_rises_with_roughness,rlp_less_sensitive,e_changes_little,analytic_above_random,random_above_N_T1,rlp_more_above_N_T1
# Measured margins at this scale: rlp_less_sensitive 38.6 % (RLP) against 40.3 % (RDP) G0 fall at
# 0.1 MPa; cutoff_difference_fades on RDP 25.3 % at 1 MPa against 28.4 % at 0.1 MPa (paper scale:
# docs/paper/). Contacts above N_T1 at S_q = 0.5 um (smooth states, 0.1 MPa): RDP 28.2 %, RLP 45.6 %.
