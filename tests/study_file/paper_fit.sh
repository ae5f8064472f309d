#!/usr/bin/env bash
# paper_fit.sh BUILD WORK: studies/paper-fit.toml is the paper's study (studies/paper.toml) with smaller
# random samples, a shorter lattice, starts shared between roughnesses, RDP's frictionless stage ended
# "at_least", the random waves re-seated otherwise, no VTK snapshots and no undamped check, nothing
# else changed: the two effective studies the planner writes differ only in samples.random_particles,
# samples.random_aspect (per packing: 6 D RDP, 7 D RLP), samples.fcc_layers (100 layers against 200,
# the same cross-section), samples.shared_start (RDP: the smooth start; RLP: the 0.5 um one),
# samples.shared_start_remade (false: the sharing paths go straight to 0.1 MPa),
# samples.frictionless_end ("at_least"), samples.undamped_check_steps (0), wave.vtk_interval (0),
# wave.figures (false), wave.speed_bound (0.65 for the random packings), wave.reseat_step ("wave")
# and wave.reseat_relax_transits (4, RLP only). How close its V_S come to the paper-scale run is
# a benchmark (bench/paper_fit.sh, docs/paper/fit.md), not this test. The values are read back with
# `study-plan get`, as the planner reads them, not matched in the TOML writer's float rendering.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
"$build/study-plan" check "$root/studies/paper.toml" --out "$work/paper" > /dev/null
"$build/study-plan" check "$root/studies/paper-fit.toml" --out "$work/fit" > /dev/null
# the first line of an effective study names its file; the rest is the study itself
diff <(tail -n +2 "$work/paper/study.toml") <(tail -n +2 "$work/fit/study.toml") > "$work/differences.txt" || true
cat "$work/differences.txt"
changed=$(grep -E '^[<>]' "$work/differences.txt" | sed -E 's/^[<>] *([a-z_]+) *=.*/\1/' | sort -u | tr '\n' ' ')
[ "$changed" = "fcc_layers figures frictionless_end random_aspect random_particles reseat_relax_transits reseat_step shared_start shared_start_remade speed_bound undamped_check_steps vtk_interval " ] ||
  { echo "FAIL: paper-fit.toml changes '$changed', not only the samples' sizes, the shared starts and their remaking, the frictionless stage's end, the undamped check, the snapshots, the wave figures, the random waves' re-seating and their simulated time"; exit 1; }
# the values, as the planner reads them from the effective study
value() { "$build/study-plan" get "$work/fit/study.toml" "$1"; }
expect() {  # KEY VALUE WHAT
  [ "$(value "$1")" = "$2" ] || { echo "FAIL: $3 ($1 is '$(value "$1")', not '$2')"; exit 1; }
}
expect samples.random_particles "rdp 6096, rlp 8297" "not the measured sizes (RDP 6,096 and RLP 8,297 spheres)"
expect samples.random_aspect "rdp 2.38333e1, rlp 2.04286e1" "not the measured aspect ratios (143 / 6 and 143 / 7)"
expect samples.frictionless_end at_least "the preset's RDP frictionless stage does not end at_least"
expect samples.fcc_layers "4 4 100" "not the measured lattice (4 x 4 x 100)"
expect samples.shared_start "rdp true, rlp 5e-7" "the preset's random paths do not share the measured starts (RDP the smooth one, RLP the 0.5 um one)"
expect samples.undamped_check_steps 0 "the preset checks its saved states undamped"
expect wave.reseat_step wave "the preset's random waves are not re-seated in their own step"
expect wave.reseat_relax_transits "rlp 4" "the preset's RLP waves do not relax for four transits"
expect samples.shared_start_remade false "the preset's sharing paths remake their 1 kPa state"
expect wave.vtk_interval 0 "the preset writes VTK snapshots"
expect wave.figures false "the preset draws each wave's figures"
expect wave.speed_bound "fcc 0.85, rdp 0.65, rlp 0.65" "the preset's random waves are not planned at 0.65 of the analytic V"
echo "paper-fit.toml: the paper's study with random samples of 6,096 (RDP) and 8,297 (RLP) spheres and a 4 x 4 x 100 lattice, shared starts not remade (RDP smooth, RLP 0.5 um), RDP's frictionless stage ended at_least, no undamped check, no VTK snapshots, no wave figures, random waves re-seated in their own step (RLP after four transits of relaxation) and planned at 0.65 of the analytic V"
