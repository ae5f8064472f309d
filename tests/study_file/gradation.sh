#!/usr/bin/env bash
# gradation.sh BUILD WORK: particles.gradation (studies/gradation.toml at 500 spheres, S_q = 0, 0.1 MPa;
# docs/gradation.md): a grading curve of 2.0-3.2 mm (50 % passing at 2.54 mm) as 20 size classes of 5 %.
#  - the prepared state's grading curve (its spheres' radii, by mass) is within 5.5 % passing of the one
#    asked for everywhere: the classes' staircase allows 5 %, LIGGGHTS' rounding of 500 spheres over 20
#    classes about 0.5 % more (measured 3.3 %); a state of one size (all at 2.54 mm) is 50 % off;
#  - its Sauter mean d32 (sum d^3 / sum d^2 of the radii) equals the planned classes' closed form
#    1 / sum(w_i / d_i), the D of the servo and the analytic model, within 1 % (measured -0.11 %);
#  - the manifest records the size classes; the study runs to V_S.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
status=0
bash "$root/scripts/study.sh" "$root/studies/gradation.toml" --out "$work/study" --n 500 --S_q 0 --sigma 1e5 > "$work/study.txt" ||
  { tail -20 "$work/study.txt"; exit 1; }
state=$work/study/states/rdp_Sq0/rdp_sigma1e5
"$build/grading-curve" --state "$state" --study "$work/study/study.toml" --max-difference 5.5 --d32-tolerance 0.01 --csv "$work/grading.csv" || status=1
grep -q '^size_classes = ' "$state.manifest.toml" || { echo "the manifest does not record the size classes"; status=1; }
[ -n "$(bash "$root/tests/csv_value.sh" "$work/study/results.csv" V_pp)" ] || { echo "no V_S"; status=1; }
echo "-- one size is not this grading (the check can fail)"
sed -E 's/^gradation = .*/gradation = [[2.539e-3, 0], [2.541e-3, 100]]/; s/^gradation_accuracy = .*/gradation_accuracy = 20.0/' \
  "$work/study/study.toml" > "$work/one_size.toml"
if "$build/grading-curve" --state "$state" --study "$work/one_size.toml" --max-difference 5.5 > "$work/one_size.txt"; then
  echo "a graded state passes as one of a single size"; status=1
fi
exit $status
