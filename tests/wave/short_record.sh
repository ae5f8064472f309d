#!/usr/bin/env bash
# short_record.sh BUILD STUDY DIR: a wave slower than wave-plan planned for (wave.speed_bound) has a
# record that ends inside the receiver's window (its first major peak plus one transit): its V_S,P-P
# is still read, but wave-spectrum gives no gain from a window cut short. The S_q = 0, 0.1 MPa wave
# of the 80-layer lattice (t_R 0.285 ms, transit 0.269 ms: window to 0.554 ms; 36,000 steps of
# 2e-8 s) is declared a run of 25,000 steps (0.5 ms) and its records cut there.
set -euo pipefail
build=$1; study=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"
from=$study/waves/fcc_Sq0_sigma1e5; w=$dir/fcc_Sq0_sigma1e5
fail() { echo "FAIL: $*"; exit 1; }
grep -q '^steps_run 36000$' "$from.wave.txt" || fail "the fixture's wave is not the one this test cuts"
sed -e 's/^steps_run .*/steps_run 25000/' -e 's/^t_run .*/t_run 0.0005/' "$from.wave.txt" > "$w.wave.txt"
awk '/^#/ || $1 <= 0.0005000001' "$from.walls.txt" > "$w.walls.txt"
awk '/^ITEM: TIMESTEP/ { getline step; keep = step <= 25200; if (keep) print; if (keep) print step; next }
     keep' "$from.line.dump" > "$w.line.dump"
status=0; "$build/wave-velocity" --run "$w" --no-plot > "$dir/velocity.txt" || status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || fail "wave-velocity exit $status on the cut record"
grep -q '^p-p,537.679815,' "$w.velocity.csv" || fail "V_S,P-P of the cut record is not the whole record's 537.679815 m/s: $(grep p-p "$w.velocity.csv")"
grep -q '^dl-dt,546.02227,' "$w.velocity.csv" || fail "V_S,dL/dt of the cut record is not the whole record's 546.02227 m/s"
status=0; "$build/wave-spectrum" --run "$w" > "$dir/spectrum.txt" || status=$?
[ "$status" -eq 3 ] || fail "wave-spectrum exit $status on a record shorter than its window (3 expected)"
grep -q '^,,,0.1,not resolved: record too short (the receiver.s window ends at 0.00055[0-9]* s but the record at 0.0005 s: the wave is slower than wave.speed_bound' "$w.cutoff.csv" ||
  { cat "$w.cutoff.csv"; fail "the cut-off record does not say the record is too short, and where the window ends"; }
[ ! -e "$w.spectrum.csv" ] || fail "a spectrum was written from a window cut short"
echo "a record cut at 0.5 ms inside the receiver's window: P-P and dL/dt as the whole record's, cut-off not resolved: $(tail -1 "$w.cutoff.csv" | cut -d, -f5)"
