#!/usr/bin/env bash
# Benchmark (not a test): per-step cost of rough+rough against stock hertz+history on the paper's
# 3,200-sphere FCC lattice, all models timed in ONE LIGGGHTS process, alternating, repeated; prints the
# median loop time per model and its ratio to stock (bench-figures contact-cost). Target (issue 2):
# rough/stock <= 1.10.
#   bench/contact_cost.sh [BUILD_DIR] [STEPS] [REPEATS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)   # absolute: the benchmark runs in a scratch folder
steps=${2:-2000}
repeats=${3:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$build/liggghts-rough" -in "$here/../decks/tests/benchmark_contact_cost.liggghts" -var deckdir "$here/../decks" \
  -var material "$build/paper_material.liggghts" \
  -var steps "$steps" -var repeats "$repeats" -var S_q_rough "${S_q_ROUGH:-1e-6}" -log bench.log > /dev/null
echo "contact cost on the 3,200-sphere FCC lattice: $steps steps x $repeats repeats per model, serial, $(date -u +%F)"
"$build/bench-figures" contact-cost --log bench.log
