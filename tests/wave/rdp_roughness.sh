#!/usr/bin/env bash
# rdp_roughness.sh BUILD DIR: the paper's roughness result on a random dense packing of 2,000 spheres
# (two RDP paths to 1 MPa and four waves through the study driver, about 4 min on one core): V_S falls
# with S_q, more at 0.1 than at 1 MPa (measured: 363.8 -> 280.7 m/s, -22.8 %, at 0.1 MPa; 542.2 ->
# 502.2 m/s, -7.4 %, at 1 MPa).
set -euo pipefail
build=$1; dir=$2
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
rm -rf "$dir"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/study.sh" --out "$dir" --packings rdp --S_q '0 1e-6' --sigma '1e5 1e6' --n 2000 --vtk-dt 0
"$here/check_qualitative.sh" "$dir" 1 rdp '100000 1000000'
"$here/check_qualitative.sh" "$dir" 2 rdp '100000 1000000'
