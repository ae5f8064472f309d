#!/usr/bin/env bash
# tangential_form.sh BUILD WORK: law.tangential_form reaches LIGGGHTS from the study file, and
#  - the total form's states are its own: the plan names `tangential history`, the manifest records the
#    form, and a state made incrementally is refused for a total-form study (the resume rule);
#  - on the FCC lattice, which carries no tangential force before the pulse (its contacts are loaded
#    along their normals by symmetry), the two forms give the same V_S: they differ by the integral of
#    s dk_T, second order in the pulse's amplitude (docs/tangential_form.md). Measured 3e-7; 1e-5 leaves
#    room for the picking's rounding, and a wrong stiffness (secant for tangent, or the incremental
#    form's force read as a displacement) moves V_S by percent.
# The contact-level test that tells the forms apart is liggghts.tangential_form.* (tests/CMakeLists.txt).
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
status=0
for form in incremental total; do
  bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out "$work/$form" --S_q 1e-6 --sigma 1e5 --dt 2e-8 \
    --set "law.tangential_form=\"$form\"" > "$work/$form.txt" || { tail -20 "$work/$form.txt"; exit 1; }
done
name=fcc_Sq1e-6_sigma1e5
grep -Eq "^variable tangential_model +index history " "$work/total/waves/$name.plan.liggghts" ||
  { echo "the total form's wave does not run tangential history"; status=1; }
grep -Eq "^variable tangential_model +index rough " "$work/incremental/waves/$name.plan.liggghts" ||
  { echo "the incremental form's wave does not run tangential rough"; status=1; }
grep -Eq "^tangential_form = .total.$" "$work/total/states/fcc/$name.manifest.toml" ||
  { echo "the total form's state manifest does not record the form"; status=1; }
! grep -q "^tangential_form" "$work/incremental/states/fcc/$name.manifest.toml" ||
  { echo "the incremental (paper's) state manifest records a form: older states would be refused"; status=1; }
echo "-- an incremental state is refused for a total-form study"
if bash "$root/scripts/prepare-fcc.sh" --study "$work/total/study.toml" --out "$work/incremental/states/fcc" --S_q 1e-6 --sigma 1e5 \
    > "$work/refused.txt" 2>&1; then
  echo "prepare-fcc.sh kept an incremental state for a total-form study"; status=1
elif ! grep -q "law.tangential_form: (not set) -> \"total\"" "$work/refused.txt"; then
  echo "the refusal does not name law.tangential_form:"; tail -5 "$work/refused.txt"; status=1
fi
echo "-- FCC, no tangential pre-load: total form against incremental"
"$build/velocity-compare" --run "$work/total/waves/$name" --reference "$work/incremental/waves/$name" --tolerance 1e-5 || status=1
exit $status
