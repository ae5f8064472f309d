#!/usr/bin/env bash
# Benchmark (not a test): per-step cost of rough+rough against stock hertz+history on the paper's
# 3,200-sphere FCC lattice, all models timed in ONE LIGGGHTS process, alternating, repeated; prints the
# median loop time per model and its ratio to stock. Target (issue 2): rough/stock <= 1.10.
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
grep -E '^BENCHMARK|^Loop time' bench.log | paste - - | awk '
  { split($2, m, "="); split($3, s, "="); key = m[2] " S_q=" s[2]; t = $8; atoms = $16
    n[key]++; times[key, n[key]] = t; if (!(key in order)) { order[key] = ++k; names[k] = key } }
  function median(key,   i, j, a, c, tmp) {
    c = n[key]; for (i = 1; i <= c; i++) a[i] = times[key, i]
    for (i = 1; i <= c; i++) for (j = i + 1; j <= c; j++) if (a[j] < a[i]) { tmp = a[i]; a[i] = a[j]; a[j] = tmp }
    return (c % 2) ? a[(c + 1) / 2] : (a[c / 2] + a[c / 2 + 1]) / 2 }
  END {
    ref = median(names[1])
    printf "%-30s %12s %18s %10s\n", "model", "median [s]", "particle-steps/s", "ratio"
    for (i = 1; i <= k; i++) { t = median(names[i]);
      printf "%-30s %12.4f %18.3e %10.3f\n", names[i], t, atoms * '"$steps"' / t, t / ref }
  }'
