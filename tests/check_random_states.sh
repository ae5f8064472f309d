#!/usr/bin/env bash
# check_random_states.sh RDP_DIR RLP_DIR: the small random packings prepared to 1 kPa and 0.1 MPa.
# - Every state within the ranges known for monodisperse spheres (check_random_ranges.sh).
# - RLP is looser than RDP at 0.1 MPa: higher void ratio, lower C_N (rattlers removed).
set -euo pipefail
here=$(dirname "$0")
for sigma in 1e3 1e5; do
  "$here/check_random_ranges.sh" "$1/rdp_sigma$sigma.summary.csv" rdp
  "$here/check_random_ranges.sh" "$2/rlp_sigma$sigma.summary.csv" rlp
done
paste -d, <(sed -n 2p "$1/rdp_sigma1e5.summary.csv") <(sed -n 2p "$2/rlp_sigma1e5.summary.csv") |
  awk -F, -v n="$(head -1 "$1/rdp_sigma1e5.summary.csv" | tr ',' '\n' | wc -l)" '{
    e_d = $13; z_d = $16; e_l = $(13 + n); z_l = $(16 + n)
    ok = e_l > e_d && z_l < z_d
    printf "0.1 MPa: RDP e = %.4f, C_N = %.3f; RLP e = %.4f, C_N = %.3f: %s\n", e_d, z_d, e_l, z_l,
           ok ? "RLP looser than RDP" : "FAILED: RLP is not looser than RDP"
    exit !ok }'
