#!/usr/bin/env bash
# check_random_ranges.sh SUMMARY.csv rdp|rlp: solid fraction phi = 1/(1+e) and C_N (rattlers removed) of a
# small random packing within the ranges known for monodisperse spheres:
#   frictionless (RDP up to 1 kPa): random close packing phi_J ~ 0.64, isostatic Z = 6 (O'Hern et al.,
#   PRE 68, 011306, 2003); mu = 0.15: phi ~ 0.59-0.62 and Z ~ 4.5-5.5 (Silbert, Soft Matter 6, 2918, 2010;
#   random loose packing down to phi = 0.555 in the mu -> infinity limit, Onoda & Liniger, PRL 64, 2727,
#   1990). The samples are small and bounded by flat walls, whose layering lowers phi by a few per cent,
#   so the ranges held are: RDP phi 0.58-0.66, C_N 5.3-6.3; RLP phi 0.55-0.63, C_N 4.2-5.6.
set -euo pipefail
sed -n 2p "$1" | awk -F, -v p="$2" '{
  phi = 1 / (1 + $13); z = $16
  if (p == "rdp") ok = phi >= 0.58 && phi <= 0.66 && z >= 5.3 && z <= 6.3
  else ok = phi >= 0.55 && phi <= 0.63 && z >= 4.2 && z <= 5.6
  printf "%s: e = %.4f, phi = %.4f, C_N (no rattlers) = %.3f: %s\n", p, $13, phi, z, ok ? "within range" : "OUT OF RANGE"
  exit !ok }'
