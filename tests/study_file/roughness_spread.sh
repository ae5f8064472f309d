#!/usr/bin/env bash
# roughness_spread.sh BUILD WORK: a log-normal spread of S_q over the spheres (particles.roughness_cv,
# studies/roughness-spread.toml at 500 spheres, 0.1 MPa) runs end to end, and
#  - LIGGGHTS holds it: the rough state's spheres carry the planned number of roughness types, and every
#    saved contact force follows the law of its two types' S_q (critical-timestep --force-tolerance 1e-9;
#    measured 3e-15, rounding), which the mean S_q's law would miss by far;
#  - the realised roughness is the distribution asked for: mean and coefficient of variation of the 500
#    spheres' S_q within 15 % (roughness-types). The sampling spread of the mean is cv/sqrt(500) = 2.2 %
#    and of the coefficient of variation about 3-4 %, so 15 % is 4-7 of them; a sample left at one type
#    misses the mean by 60 % and the spread by 100 %;
#  - a zero spread is exactly the single-value study: the smooth row (a spread of zero roughness) gives
#    the V_S of the same study with roughness_cv = 0 to every digit, and the stored reference
#    (tests/reference/random_small_vs.csv, made before spreads existed; measured: to its last digit);
#    with roughness_cv = 0 the rough row plans one type and records no spread, so its states are those of
#    a study without the key.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
source "$root/scripts/lib.sh"
rm -rf "$work"; mkdir -p "$work"
status=0
scene=(--n 500 --sigma 1e5 --dt 2e-8 --vtk-dt 0)
bash "$root/scripts/study.sh" "$root/studies/roughness-spread.toml" --out "$work/spread" "${scene[@]}" > "$work/spread.txt" ||
  { tail -20 "$work/spread.txt"; exit 1; }
bash "$root/scripts/study.sh" "$root/studies/roughness-spread.toml" --out "$work/uniform" --S_q "0 1e-6" --set particles.roughness_cv=0.0 "${scene[@]}" \
  > "$work/uniform.txt" || { tail -20 "$work/uniform.txt"; exit 1; }
rough=$work/spread/states/rdp_Sq1e-6/rdp_sigma1e5
echo "-- the rough state's types and forces"
types=$("$root/tests/csv_value.sh" "$work/spread/waves/rdp_Sq1e-6_sigma1e5.critical.csv" roughness_types)
[ "$types" = 8 ] || { echo "the rough state has $types roughness types, the planner's count for cv 0.5 at accuracy 0.02 is 8"; status=1; }
"$build/critical-timestep" --state "$rough" --force-tolerance 1e-9 | tail -1 || status=1
echo "-- the realised distribution"
"$build/roughness-types" --state "$rough" --tolerance 0.15 || status=1
echo "-- zero spread: the single-value study"
"$build/velocity-compare" --run "$work/spread/waves/rdp_Sq0_sigma1e5" --reference "$work/uniform/waves/rdp_Sq0_sigma1e5" --tolerance 0 || status=1
bash "$root/tests/wave/check_random_reference.sh" "$root/tests/reference/random_small_vs.csv" rdp "$work/spread/waves/rdp_Sq0_sigma1e5" \
  "$work/spread/states/rdp_Sq0/rdp_sigma1e5" || status=1
grep -Eq "^variable roughness_types +index 1 " "$work/uniform/states/rdp_Sq1e-6/rdp_sigma1e5.inputs.liggghts" ||
  { echo "roughness_cv = 0 does not plan one type"; status=1; }
! grep -q "^roughness_cv" "$work/uniform/states/rdp_Sq1e-6/rdp_sigma1e5.manifest.toml" ||
  { echo "roughness_cv = 0 records a spread: its states would not be those of a study without the key"; status=1; }
echo "-- the spread's V_S beside the uniform roughness (one 500-sphere realisation each; reported, not held)"
"$build/velocity-compare" --run "$work/spread/waves/rdp_Sq1e-6_sigma1e5" --reference "$work/uniform/waves/rdp_Sq1e-6_sigma1e5" --tolerance 1 || true
exit $status
