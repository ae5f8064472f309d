#!/usr/bin/env bash
# shared_start_per_packing.sh BUILD WORK: samples.shared_start as a table ({ rdp = true, rlp = false })
# shares the start of the packings it names true and no other: the planner starts RDP's rough paths
# from RDP S_q = 0's frictionless 1 kPa state and gives every RLP path a cloud of its own; one boolean
# still shares both (or neither); a roughness shares its path's start with the roughnesses listed
# after it only ({ rdp = true, rlp = 5e-7 }: RLP's smooth path jams its own cloud, S_q = 1 um starts
# from S_q = 0.5 um's 1 kPa state); a list shares its first roughness' start with the others in it
# ({ rdp = true, rlp = [5e-7, 0, 1e-6] }: S_q = 0.5 um jams RLP's cloud for all three, and its path is
# run first); `study-plan get` prints the table per packing and a single word where the packings agree.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $1"; exit 1; }
study() {  # study NAME VALUE: studies/paper.toml with samples.shared_start = VALUE
  sed "s/^random_seed = .*/&\nshared_start = $2/" "$root/studies/paper.toml" > "$work/$1.toml"
  "$build/study-plan" check "$work/$1.toml" > /dev/null
}
# starts NAME PACKING: the start= of each rough path of PACKING, one line each ("own" for none)
starts() {
  "$build/study-plan" jobs "$work/$1.toml" --out "$work/$1" --kind run |
    grep "step=prepare packing=$2 " | grep -v 'S_q=0 ' |
    sed -E "s/.*start='([^']*)'.*/\1/; s/^$/own/"
}
study mixed '{ rdp = true, rlp = false }'
study both true
study neither false
study rough '{ rdp = true, rlp = 5e-7 }'
study listed '{ rdp = true, rlp = [5e-7, 0, 1e-6] }'
rdp_start=$work/mixed/states/rdp_Sq0/rdp_sigma1e3_frictionless
[ "$(starts mixed rdp | sort -u)" = "$rdp_start" ] || fail "RDP's rough paths do not start from $rdp_start: $(starts mixed rdp | tr '\n' ' ')"
[ "$(starts mixed rlp | wc -l)" -eq 2 ] && [ "$(starts mixed rlp | sort -u)" = own ] || fail "an RLP path has a shared start: $(starts mixed rlp | tr '\n' ' ')"
echo "mixed: RDP's rough paths start from its smooth path's frictionless state, RLP's paths are their own"
[ "$(starts both rlp | sort -u)" = "$work/both/states/rlp_Sq0/rlp_sigma1e3" ] || fail "true does not share RLP's start"
[ "$(starts neither rdp | sort -u)" = own ] || fail "false shares RDP's start"
echo "one boolean: both packings or neither"
path_start() {  # path_start NAME PACKING S_Q: the start= of that path ("own" for none)
  "$build/study-plan" jobs "$work/$1.toml" --out "$work/$1" --kind run | grep "step=prepare packing=$2 S_q=$3 " |
    sed -E "s/.*start='([^']*)'.*/\1/; s/^$/own/"
}
[ "$(path_start rough rlp 0)" = own ] && [ "$(path_start rough rlp 5e-7)" = own ] ||
  fail "with rlp = 5e-7 the RLP paths of S_q = 0 and 0.5 um do not make their own starts"
[ "$(path_start rough rlp 1e-6)" = "$work/rough/states/rlp_Sq5e-7/rlp_sigma1e3" ] ||
  fail "with rlp = 5e-7 RLP S_q = 1 um does not start from S_q = 0.5 um's 1 kPa state: $(path_start rough rlp 1e-6)"
[ "$(path_start rough rdp 1e-6)" = "$work/rough/states/rdp_Sq0/rdp_sigma1e3_frictionless" ] || fail "rdp = true in the table with a roughness"
echo "a roughness: the paths listed after it share its start, those before make their own"
[ "$("$build/study-plan" get "$work/mixed.toml" samples.shared_start)" = "rdp true, rlp false" ] || fail "get of the table"
[ "$("$build/study-plan" get "$work/both.toml" samples.shared_start)" = true ] || fail "get of true"
[ "$("$build/study-plan" get "$work/neither.toml" samples.shared_start)" = false ] || fail "get of false"
[ "$("$build/study-plan" get "$work/rough.toml" samples.shared_start)" = "rdp true, rlp 5e-7" ] || fail "get of a roughness"
echo "get: per packing where they differ"
[ "$(path_start listed rlp 5e-7)" = own ] || fail "with rlp = [5e-7, 0, 1e-6] RLP S_q = 0.5 um does not make its own start"
for q in 0 1e-6; do
  [ "$(path_start listed rlp $q)" = "$work/listed/states/rlp_Sq5e-7/rlp_sigma1e3" ] ||
    fail "with rlp = [5e-7, 0, 1e-6] RLP S_q = $q does not start from S_q = 0.5 um's 1 kPa state: $(path_start listed rlp $q)"
done
order=$("$build/study-plan" jobs "$work/listed.toml" --out "$work/listed" --kind run | grep "step=prepare packing=rlp " |
  sed -E 's/.* S_q=([^ ]*) .*/\1/' | tr '\n' ' ')
[ "$order" = "5e-7 0 1e-6 " ] || fail "the path that makes the shared start is not run first: $order"
[ "$("$build/study-plan" get "$work/listed.toml" samples.shared_start)" = "rdp true, rlp [5e-7, 0, 1e-6]" ] || fail "get of a list"
echo "a list: its first roughness' start for the others listed, that path run first"
