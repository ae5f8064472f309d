#!/usr/bin/env bash
# anisotropic_random.sh BUILD WORK: stress.ratios on a random packing (studies/anisotropic-stress.toml at
# 500 spheres, S_q = 0, p' = 0.1 and 0.4 MPa, sigma_x = 0.7 sigma_y = 0.7 sigma_z; docs/anisotropic_stress.md):
#  - the servo steers each axis to its own target: the saved state's stresses from LIGGGHTS' contact and
#    wall forces (packing-state, not the servo's own measure) are within 1 % of each principal stress, and
#    more than 5 % off the isotropic p' (sigma_x is 22 % below it), so an isotropic state cannot pass;
#  - the 1 kPa start stays isotropic (its manifest has no ratios);
#  - V_S follows the stress along its polarisation (Roesler 1979): the fit of V_S,zp = C sigma_z^a
#    sigma_p^b sigma_o^c over the x- and y-polarised waves gives b - c in [0.03, 0.4] (sands: 0.08-0.13;
#    this sample measured 0.16; a y-wave run as an x-wave gives 0, swapped polarisations a negative value)
#    and n = a + b + c in [0.1, 0.4] (measured 0.19; a Hertzian packing of fixed fabric gives 1/6).
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LIGGGHTS_ROUGH_BUILD=$build
rm -rf "$work"; mkdir -p "$work"
status=0
bash "$root/scripts/study.sh" "$root/studies/anisotropic-stress.toml" --out "$work/study" --n 500 --S_q 0 > "$work/study.txt" ||
  { tail -20 "$work/study.txt"; exit 1; }
states=$work/study/states/rdp_Sq0
for sigma in 1e5 4e5; do
  echo "-- p' = $sigma Pa: each principal stress from LIGGGHTS' forces"
  "$build/packing-state" --state "$states/rdp_sigma$sigma" --sigma $sigma --ratios 0.7 1 --tolerance 0.01 --summary "$work/check.csv" || status=1
  if "$build/packing-state" --state "$states/rdp_sigma$sigma" --sigma $sigma --tolerance 0.05 --summary "$work/check.csv" > "$work/isotropic.txt"; then
    echo "the state passes as isotropic at p' = $sigma Pa: the servo did not steer the axes apart"; status=1
  fi
done
! grep -q '^ratios' "$states/rdp_sigma1e3.manifest.toml" || { echo "the 1 kPa start is not isotropic"; status=1; }
grep -q '^ratios' "$states/rdp_sigma1e5.manifest.toml" || { echo "the 0.1 MPa state's manifest does not record the ratios"; status=1; }
echo "-- V_S's stress exponents"
"$build/wave-directions" --dir "$work/study" --check-b-minus-c 0.03 0.4 --check-n 0.1 0.4 || status=1
exit $status
