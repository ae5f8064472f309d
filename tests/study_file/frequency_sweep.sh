#!/usr/bin/env bash
# frequency_sweep.sh BUILD WORK: wave.frequency = [20, 40, 60] kHz (studies/frequency-sweep.toml, an
# 80-layer FCC lattice, S_q 0 and 1 um at 0.1 MPa) runs every state at each frequency, and
#  - the phase velocity measured from the line traces at each driving frequency agrees with the layer
#    chain's dispersion relation (docs/wave_analytic.md, "Dispersion") within 0.2 % (measured: -0.02 % to
#    -0.05 %; the relation falls by 6-13 % smooth and 4-13 % rough between 20 and 60 kHz, so a method
#    blind to frequency fails);
#  - the measured phase velocity falls with frequency by at least 3 % from the first to the last;
#  - the main frequency's waves keep their plain names and make results.csv (one row per state), the
#    others are named _f<f>; the report has the sweep's table and both figures.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"
bash "$root/scripts/study.sh" "$root/studies/frequency-sweep.toml" --out "$work" > "$work.txt" || { tail -20 "$work.txt"; exit 1; }
status=0
[ -f "$work/waves/fcc_Sq0_sigma1e5.manifest.toml" ] && [ -f "$work/waves/fcc_Sq1e-6_sigma1e5_f6e4.manifest.toml" ] ||
  { echo "the sweep's waves are not named WAVE and WAVE_f<f>"; status=1; }
rows=$(awk 'END { print NR - 1 }' "$work/results.csv")
[ "$rows" = 2 ] || { echo "results.csv has $rows rows, expected 2 (the main frequency's waves)"; status=1; }
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++; key = $c["S_q"]; r = $c["phase_vs_chain"]
    printf "S_q %s f %s Hz: phase velocity %s m/s, chain %s m/s (group %s): ratio %s\n", key, $c["f_Hz"], $c["V_phase"], $c["V_phase_chain"], $c["V_group_chain"], r
    if (r == "" || r < 0.998 || r > 1.002) { print "  outside 0.2 %"; bad = 1 }
    if (!(key in first)) first[key] = $c["V_phase"]; last[key] = $c["V_phase"] }
  END { for (k in first) { drop = 1 - last[k] / first[k]; printf "S_q %s: the phase velocity falls by %.2f %% from the first to the last frequency\n", k, 100 * drop
          if (drop < 0.03) bad = 1 }
        if (n != 6) { print "expected 6 rows, got " n; bad = 1 }
        exit bad }' "$work/sweep.csv" || status=1
for figure in sweep.png sweep_gain.png; do [ -s "$work/$figure" ] || { echo "no $figure"; status=1; }; done
grep -q "^## Frequency sweep" "$work/report.md" || { echo "the report has no sweep section"; status=1; }
exit $status
