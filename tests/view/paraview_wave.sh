#!/usr/bin/env bash
# paraview_wave.sh BUILD WORK PWAVE: a wave opened in the real ParaView (Debian's 5.11, under Xvfb) through
# scripts/paraview.sh shows the wavefront: an S-wave through a 40-layer FCC state at 0.1 MPa and the P-wave
# of the wave.pwave fixture, each rendered at the moment the pulse is halfway (the default) and at t = 0,
# when the sample is at rest and the only colours are the legend's. image-check requires the sample in the
# picture (not blank) and, at the halfway moment, at least 1 % more of it coloured than at rest (measured:
# 10.4 % against 6.6 % on the paper's 200-layer FCC: the pulse spans about 20 of its 200 layers). Also: a run
# without snapshots, a state the user saved under the run's name, a missing array and a cut .pvd are refused
# by name. The report's snapshots of the S-wave (wave-snapshots, VTK rendering under Xvfb) show the wavefront
# coloured below their legend strip (at least 5 % of the sample; measured: 24.7 % on these four moments).
set -euo pipefail
build=$1; work=$2; pwave=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
expect=$root/tests/expect_error.sh
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"; cd "$work"
checks=0; ok() { checks=$((checks + 1)); echo "ok: $*"; }
bash "$root/scripts/prepare-fcc.sh" --out states --S_q 0 --sigma 1e5 --layers-z 40 > /dev/null
bash "$root/scripts/wave.sh" --state states/fcc_Sq0_sigma1e5 --out s --vtk-dt 1e-5 > /dev/null
cp "$pwave"/p.* "$pwave"/p_*.vt? .
for run in s p; do
  bash "$root/scripts/paraview.sh" "$run" --screenshot "$run.png"
  bash "$root/scripts/paraview.sh" "$run" --time 0 --screenshot "$run.rest.png"
  "$build/image-check" --png "$run.rest.png" > /dev/null && ok "$run: the sample at rest is on screen"
  "$build/image-check" --png "$run.png" --rest "$run.rest.png" && ok "$run: the wavefront is coloured"
done
# the report's pictures of the same run, made by wave.sh without ParaView (VTK's own rendering, gnuplot)
"$build/image-check" --png s.snapshots.png --skip-top 70 --min-coloured 0.05 && ok "the report's snapshots show the coloured wavefront"
"$build/image-check" --png s.spacetime.png > /dev/null && ok "the space-time picture is drawn"
grep -q 'value="c_disp\[1-3\]"' s.pvsm && grep -q '"VectorComponent".*value="0"' s.pvsm && grep -q '"VectorComponent".*value="2"' p.pvsm &&
  ok "S-wave coloured by u_x, P-wave by u_z"

echo "-- refused"
bash "$root/scripts/wave.sh" --state states/fcc_Sq0_sigma1e5 --out novtk --vtk-dt 0 > /dev/null
"$expect" "novtk: the run has no VTK snapshots index" bash "$root/scripts/paraview.sh" novtk --screenshot x.png
echo '<ParaView><!-- saved by a user --></ParaView>' > mine.pvsm
"$expect" "mine.pvsm exists and was not written by paraview-state" "$build/paraview-state" --run s --out mine.pvsm
grep -q "saved by a user" mine.pvsm && ok "a state the user saved is kept"
"$expect" "no point array 'c_vel' \(it has: id, radius, c_disp\[1-3\]\)" "$build/paraview-state" --run s --out x.pvsm --displacement c_vel
head -c 300 s.pvd > cut.pvd; cp s.wave.txt cut.wave.txt
"$expect" "cut.pvd: not valid XML" "$build/paraview-state" --run cut --out x.pvsm
ok "bad inputs named"
echo "$checks checks passed"
[ "$checks" -eq 9 ]
