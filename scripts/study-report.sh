#!/usr/bin/env bash
# Writes DIR/report.md for a finished study (scripts/study.sh): the tables and figures in one Markdown file.
#   scripts/study-report.sh DIR "PACKINGS" "S_Q" "SIGMAS"
set -euo pipefail
dir=$1; packings=$2; roughness=$3; stresses=$4
{
  echo "# liggghts-rough study report"
  echo
  echo "Generated $(date -u +%Y-%m-%dT%H:%MZ) by scripts/study.sh: packings $packings; S_q = $roughness m; sigma' = $stresses Pa."
  echo "Shear waves: one period of a phase-shifted sine, f = 20 kHz, 2A = 20 nm; mu = 0.2 during the wave; no damping."
  echo "Picking rules and the analytical model: README.md (Picking rules) and docs/wave_analytic.md."
  echo
  echo "## V_S, G0, n and cut-off frequency against sigma' and S_q (paper Tables 1-2, Fig. 8)"
  echo
  cat "$dir/g0.md"
  echo
  echo "Power-law fits G0 = a sigma'^n per packing and roughness (DEM and analytical):"
  echo
  echo "| packing | S_q [m] | points | n (DEM) | n (analytic) |"
  echo "|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $6 }' "$dir/g0.fits.csv"
  echo
  echo "![G0 against sigma'](g0.png)"
  echo
  echo "## Contact normal forces at the lowest stress (paper Fig. 9)"
  echo
  echo '```'
  cat "$dir/forces.txt"
  echo '```'
  echo
  echo "![force distribution](forces.png)"
  echo
  echo "## Wave records"
  echo
  for f in "$dir"/waves/*.velocity.csv; do
    w=$(basename "$f" .velocity.csv)
    echo "### $w"
    echo
    echo "![stresses](waves/$w.signals.png) ![line](waves/$w.line.png) ![spectrum](waves/$w.spectrum.png)"
    echo
    if [ -f "$dir/waves/$w.pvd" ]; then echo "ParaView: open waves/$w.pvd (wave time in seconds)."; echo; fi
  done
} > "$dir/report.md"
