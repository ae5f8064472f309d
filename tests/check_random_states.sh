#!/usr/bin/env bash
# check_random_states.sh RDP_DIR RLP_DIR: the small random packings prepared to 1 kPa and 0.1 MPa.
# - RLP is looser than RDP at 0.1 MPa: higher void ratio, lower C_N.
# - Ranges known for monodisperse spheres (solid fraction phi = 1/(1+e); C_N without rattlers):
#   frictionless (RDP up to 1 kPa): random close packing phi_J ~ 0.64, isostatic Z = 6 (O'Hern et al.,
#   PRE 68, 011306, 2003); mu = 0.15 (RLP): phi ~ 0.59-0.62 and Z ~ 4.5-5.5 (Silbert, Soft Matter 6, 2918,
#   2010; random loose packing down to phi = 0.555 in the mu -> infinity limit, Onoda & Liniger, PRL 64,
#   2727, 1990). The samples are small and bounded by flat walls, whose layering lowers phi by a few per
#   cent, so the ranges held are: RDP phi 0.58-0.66, C_N 5.3-6.3; RLP phi 0.55-0.63, C_N 4.2-5.6.
set -euo pipefail
row() { sed -n 2p "$1"; }
rdp=$(row "$1/rdp_sigma1e5.summary.csv"); rlp=$(row "$2/rlp_sigma1e5.summary.csv")
row "$1/rdp_sigma1e3.summary.csv" > /dev/null; row "$2/rlp_sigma1e3.summary.csv" > /dev/null
awk -F, -v a="$rdp" -v b="$rlp" 'BEGIN {
  split(a, d, ","); split(b, l, ",")
  phi_d = 1 / (1 + d[13]); phi_l = 1 / (1 + l[13]); z_d = d[16]; z_l = l[16]
  printf "RDP: e = %.4f (phi %.4f), C_N = %.3f; RLP: e = %.4f (phi %.4f), C_N = %.3f\n", d[13], phi_d, z_d, l[13], phi_l, z_l
  ok = (l[13] > d[13]) && (z_l < z_d)
  ok = ok && phi_d >= 0.58 && phi_d <= 0.66 && z_d >= 5.3 && z_d <= 6.3
  ok = ok && phi_l >= 0.55 && phi_l <= 0.63 && z_l >= 4.2 && z_l <= 5.6
  print ok ? "within the ranges, RLP looser than RDP" : "FAILED"; exit !ok }'
