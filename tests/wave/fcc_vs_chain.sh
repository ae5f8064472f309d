#!/usr/bin/env bash
# fcc_vs_chain.sh BUILD RUN CHAIN [lattice-chain options...]: V_P-P and V_dL/dt of a LIGGGHTS wave run
# equal those of the layer-chain reference (lattice-chain with the options given: the same lattice and
# pulse, dispersion and walls included) within 0.5 %, and P-P and dL/dt agree within 3 % (paper).
set -euo pipefail
build=$1; run=$2; chain=$3; shift 3
"$build/lattice-chain" "$@" --dt 2e-8 --out "$chain" > /dev/null
"$build/wave-velocity" --run "$chain" --no-plot > /dev/null
"$build/velocity-compare" --run "$run" --reference "$chain" --tolerance 0.005 --self 0.03
