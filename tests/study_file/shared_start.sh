#!/usr/bin/env bash
# shared_start.sh BUILD WORK: samples.shared_start = true (README, "Shared start"). A 500-sphere RDP study
# with S_q 0 and 1 um at 0.1 MPa: the rough path makes no cloud of its own but starts from the smooth
# path's frictionless 1 kPa state (its first manifest names that state's digest), keeps that fabric (e
# moves by no more than the compression its softer law needs at 1 kPa, below 0.5 %: an overlap of about
# delta_1 = 1.2 um more per contact, delta/D = 4.6e-4, a volumetric strain of 1.4e-3 and (1 + e)/e times
# that in e, 0.4 %; measured on 2,000 spheres: -0.1 %), the report says what is shared, a rerun keeps
# everything, with --jobs 2 the rough path waits for the shared state and gives the same results, and
# the study's records give its tables. With samples.shared_start_remade = false the rough path has no
# 1 kPa state of its own: its 0.1 MPa state is compressed from the shared state (its manifest names that
# digest), the report says so, and its void ratio is within 0.5 % of the remade path's (the same bound
# as the fabric kept above: both follow the same shared fabric). That study's waves also relax the slow
# modes first (wave.reseat_relax_time), which their manifests, logs and its report name.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/scripts/lib.sh"
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"; cd "$work"
sed 's/^random_seed = .*/&\nshared_start = true/' "$root/studies/paper.toml" > shared.toml
grep -q '^shared_start = true' shared.toml
run() { bash "$root/scripts/study.sh" shared.toml --out st --packings rdp --S_q '0 1e-6' --sigma 1e5 --n 500 --vtk-dt 0; }
run > first.txt
smooth=st/states/rdp_Sq0/rdp_sigma1e3_frictionless
rough=st/states/rdp_Sq1e-6
checks=0; ok() { checks=$((checks + 1)); echo "ok: $*"; }

"$build/study-plan" jobs st/study.toml --out st --kind run | grep "step=prepare packing=rdp S_q=1e-6" | grep -q "start='$smooth'" &&
  ok "the planner starts the rough path from $smooth"
[ ! -e "$rough/rdp_sigma1e3_frictionless.manifest.toml" ] && [ -f "$rough/rdp_sigma1e3.manifest.toml" ] &&
  ok "the rough path has no frictionless cloud of its own"
digest=$(grep '^atoms_digest' "$smooth.manifest.toml" | cut -d"'" -f2)
grep -q "^previous_state = '$digest'" "$rough/rdp_sigma1e3.manifest.toml" &&
  ok "its 1 kPa state names the shared state's digest ($digest)"
e_shared=$(csv_value "$smooth.summary.csv" void_ratio); e_rough=$(csv_value "$rough/rdp_sigma1e3.summary.csv" void_ratio)
awk -v a="$e_shared" -v b="$e_rough" 'BEGIN { d = b / a - 1; printf "e %.4f (shared start) -> %.4f (S_q = 1 um at 1 kPa): %.3f %%\n", a, b, 100 * d; exit !(d < 0.005 && d > -0.005) }' &&
  ok "the fabric is kept"
grep -q "^Shared between roughnesses (samples.shared_start = true): the cloud" st/report.md && ok "the report says what is shared"
[ -f st/waves/rdp_Sq1e-6_sigma1e5.velocity.csv ] && ok "the rough state's wave ran"
run > second.txt
! grep -q "^  \[.*\] rdp sigma'\|^  wave " second.txt && [ "$(grep -c "kept" second.txt)" -ge 6 ] && ok "a rerun keeps every state and wave"
# two paths at once: the rough path waits in its lane for the shared state, then makes the same states
bash "$root/scripts/study.sh" shared.toml --out two --packings rdp --S_q '0 1e-6' --sigma 1e5 --n 500 --vtk-dt 0 --jobs 2 > jobs.txt
grep -q "^\[rdp S_q=1e-6\] waiting for the shared start two/states/rdp_Sq0/rdp_sigma1e3_frictionless" jobs.txt &&
  cmp -s st/results.csv two/results.csv && ok "with --jobs 2 the rough path waits for the shared state and gives the same results.csv"
# ... and fails, naming the shared state, when the path that makes it cannot (a user's file in its place)
mkdir -p bad/states/rdp_Sq0; cp two/study.toml bad/study.toml
echo "a user's file" > bad/states/rdp_Sq0/rdp_sigma1e3_frictionless.log
! bash "$root/scripts/study.sh" shared.toml --out bad --packings rdp --S_q '0 1e-6' --sigma 1e5 --n 500 --vtk-dt 0 --jobs 2 > bad.txt 2>&1 &&
  grep -q "the path that makes the shared start bad/states/rdp_Sq0/rdp_sigma1e3_frictionless ended without it" bad.txt &&
  [ "$(cat bad/states/rdp_Sq0/rdp_sigma1e3_frictionless.log)" = "a user's file" ] && ok "a shared start that cannot be made fails the paths waiting for it"
# the records of a random study (bench/paper_records.sh) give its tables, the 1 kPa starts' rows included
{ bash "$root/bench/paper_records.sh" --run st --to records && bash "$root/scripts/study-postprocess.sh" records --records; } > records.txt 2>&1 &&
  grep -q '| rdp | 1e-06 | 1000 |' records/states.md && cmp -s st/states.md records/states.md && cmp -s st/results.csv records/results.csv &&
  ok "its records give the study's state table (the 1 kPa starts' rows included) and results" || tail -3 records.txt
# straight from the shared state to the first stress
bash "$root/scripts/study.sh" shared.toml --out straight --packings rdp --S_q '0 1e-6' --sigma 1e5 --n 500 --vtk-dt 0 \
  --set samples.shared_start_remade=false --set wave.reseat_relax_time=1e-3 > straight.txt
shared=straight/states/rdp_Sq0/rdp_sigma1e3_frictionless; direct=straight/states/rdp_Sq1e-6
digest=$(grep '^atoms_digest' "$shared.manifest.toml" | cut -d"'" -f2)
[ ! -e "$direct/rdp_sigma1e3.manifest.toml" ] && grep -q "^previous_state = '$digest'" "$direct/rdp_sigma1e5.manifest.toml" &&
  ok "shared_start_remade = false: no 1 kPa state of the rough path's own, its 0.1 MPa state compressed from the shared one"
e_remade=$(csv_value "$rough/rdp_sigma1e5.summary.csv" void_ratio); e_direct=$(csv_value "$direct/rdp_sigma1e5.summary.csv" void_ratio)
awk -v a="$e_remade" -v b="$e_direct" 'BEGIN { d = b / a - 1; printf "e at 0.1 MPa %.4f (1 kPa remade) -> %.4f (straight): %.3f %%\n", a, b, 100 * d; exit !(d < 0.005 && d > -0.005) }' &&
  grep -q "straight to the first stress" straight/report.md && [ -f straight/waves/rdp_Sq1e-6_sigma1e5.velocity.csv ] &&
  grep -q "before the pulse: rdp 0.002 s of viscous" straight/report.md &&
  ok "its state keeps the fabric, its wave ran and the report says it has no 1 kPa state of its own (and names the re-seating)"
# (that study also relaxes the slow modes before the re-seating: the wave's manifest and the report say so)
grep -q '^reseat_relax_time = 0.001' straight/waves/rdp_Sq1e-6_sigma1e5.manifest.toml &&
  grep -q "^Before it, the slow modes' relaxation: rdp 0.001 s at a milder damping time constant of" straight/report.md &&
  grep -q "wave: relaxing the slow modes of" straight/waves/rdp_Sq1e-6_sigma1e5.log &&
  ok "wave.reseat_relax_time reaches the study's waves (manifest, log) and its report"
echo "$checks checks passed"
[ "$checks" -eq 13 ]
