#!/usr/bin/env bash
# paper_critical_dt.sh BUILD WORK: the critical time step of the paper-scale FCC sample at 10 MPa from its
# eigenfrequencies; the paper reports 7e-7 s from its eigenmode analysis (one significant digit: held
# within 6.5e-7 .. 7.5e-7 s).
set -euo pipefail
build=$1; work=$2
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
rm -rf "$work"
LIGGGHTS_ROUGH_BUILD=$build bash "$root/scripts/prepare-fcc.sh" --out "$work" --S_q 0 --sigma 1e7 --layers-z 200 > /dev/null
"$build/critical-timestep" --state "$work/fcc_Sq0_sigma1e7" --csv "$work/dt.csv"
dt=$("$here/../csv_value.sh" "$work/dt.csv" dt_critical)
awk -v dt="$dt" 'BEGIN { printf "critical time step %.4g s (paper: 7e-7 s)\n", dt; exit !(dt > 6.5e-7 && dt < 7.5e-7) }'
