#!/usr/bin/env bash
# study_no_figures.sh BUILD WORK: wave.figures = false leaves out each wave's own PNGs and nothing else: a
# one-wave FCC study writes none of them, its V_S and cut-off are those the postprocessors draw with their
# figures from the same records, the report still has its own figures and says where the wave's are, and
# a resumed study keeps the wave without drawing them; wave.sh asked for the figures of that kept wave
# draws them from its records, its numbers unchanged.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
args=(--packings fcc --S_q 0 --sigma 1e5 --layers-z 20 --dt 2e-8 --vtk-dt 0 --set wave.figures=false)
export LIGGGHTS_ROUGH_BUILD=$build
study=$work/study; wave=$study/waves/fcc_Sq0_sigma1e5
bash "$root/scripts/study.sh" "$root/studies/paper.toml" --out "$study" "${args[@]}" > "$work/run.txt"
[ -f "$wave.velocity.csv" ] && [ -f "$wave.cutoff.csv" ] || { echo "FAIL: the wave has no V_S or cut-off record"; exit 1; }
pngs=$(find "$study/waves" -name '*.png' | wc -l)
[ "$pngs" -eq 0 ] || { echo "FAIL: wave.figures = false, yet the wave wrote $pngs PNG(s)"; exit 1; }

# the same records, drawn with the figures into another prefix
mkdir -p "$work/drawn"
"$build/wave-velocity" --run "$wave" --out "$work/drawn/w" > /dev/null
"$build/wave-spectrum" --run "$wave" --out "$work/drawn/w" > /dev/null
[ -f "$work/drawn/w.signals.png" ] && [ -f "$work/drawn/w.spectrum.png" ] || { echo "FAIL: the postprocessors drew no figures"; exit 1; }
cmp "$wave.velocity.csv" "$work/drawn/w.velocity.csv" || { echo "FAIL: V_S without the figures differ from V_S with them"; exit 1; }
cmp "$wave.cutoff.csv" "$work/drawn/w.cutoff.csv" || { echo "FAIL: the cut-off without the figures differs"; exit 1; }
echo "ok: no wave figures, V_S and cut-off those drawn with figures ($(sed -n 2p "$wave.velocity.csv" | cut -d, -f1-2))"

grep -q '(figures of this wave not in this folder' "$study/report.md" || { echo "FAIL: the report does not say where the wave's figures are"; exit 1; }
[ -f "$study/g0.png" ] && grep -q '(g0.png)' "$study/report.md" || { echo "FAIL: the report lost its own figures"; exit 1; }
echo "ok: the report keeps its own figures and names the wave's as absent"

bash "$root/scripts/study.sh" "$root/studies/paper.toml" --out "$study" "${args[@]}" > "$work/resume.txt"
grep -q "kept   $wave\$" "$work/resume.txt" || { echo "FAIL: the resumed study did not keep the wave: $(grep -m1 'wave\|kept' "$work/resume.txt")"; exit 1; }
[ "$(find "$study/waves" -name '*.png' | wc -l)" -eq 0 ] || { echo "FAIL: the resumed study drew the wave's figures"; exit 1; }
echo "ok: resumed, the wave kept without figures"

cp "$wave.velocity.csv" "$work/velocity.before.csv"
bash "$root/scripts/wave.sh" --study "$study/study.toml" --state "$study/states/fcc/fcc_Sq0_sigma1e5" --out "$wave" > "$work/figures.txt"
grep -q "kept   $wave (its simulation; its figures drawn from its records)" "$work/figures.txt" || { echo "FAIL: the kept wave's figures were not drawn: $(cat "$work/figures.txt")"; exit 1; }
[ -f "$wave.signals.png" ] && [ -f "$wave.spectrum.png" ] || { echo "FAIL: no figures beside the kept wave"; exit 1; }
cmp "$work/velocity.before.csv" "$wave.velocity.csv" || { echo "FAIL: drawing the figures changed V_S"; exit 1; }
echo "ok: the figures of a wave kept without them are drawn when asked for, V_S unchanged"
