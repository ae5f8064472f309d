#!/usr/bin/env bash
# packing_sizes.sh BUILD WORK: samples.random_particles and samples.random_aspect as tables give each
# random packing its own sample (the planner's first stage of each path has that packing's sphere
# count and cloud aspect, and the stage's manifest names them: what a resumed study compares); a
# single number still gives both packings the same sample; the
# command line's --n and --aspect override the table; `study-plan get` prints one entry per packing.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $1"; exit 1; }
sed -e 's/^random_particles = .*/random_particles = { rdp = 4233, rlp = 8297 }/' \
    -e 's/^random_aspect = .*/random_aspect = { rdp = 28.5, rlp = 20.25 }/' "$root/studies/paper.toml" > "$work/sizes.toml"
first_stage() {  # first_stage STUDY PACKING NAME [ARGS...]
  local study=$1 packing=$2 name=$3 stage=1e3; shift 3
  [ "$packing" = rdp ] && stage=1e3_frictionless
  "$build/study-plan" random-stage --study "$study" --packing "$packing" --S_q 0 --stage "$stage" \
    --out "$work/$name" "$@" > /dev/null 2>&1
}
# has_sample NAME N ASPECT: the include and the manifest of the first stage NAME give this sample
has_sample() {
  local name=$1 n=$2 aspect=$3
  grep -Eq "^variable +n_particles +index +$n " "$work/$name.inputs.liggghts" &&
    grep -Eq "^variable +aspect +index +$aspect " "$work/$name.inputs.liggghts" &&
    grep -q "^particles = $n\$" "$work/$name.inputs.toml" ||
    fail "$name: not $n spheres with aspect $aspect ($(grep -E 'n_particles|aspect ' "$work/$name.inputs.liggghts" | tr '\n' ' '))"
  echo "$name: $n spheres, aspect $aspect"
}
first_stage "$work/sizes.toml" rdp rdp_table && has_sample rdp_table 4233 28.5
first_stage "$work/sizes.toml" rlp rlp_table && has_sample rlp_table 8297 20.25
first_stage "$root/studies/paper.toml" rlp rlp_number && has_sample rlp_number 35201 10
first_stage "$work/sizes.toml" rlp rlp_override --n 600 --aspect 3 && has_sample rlp_override 600 3
[ "$("$build/study-plan" get "$work/sizes.toml" samples.random_particles)" = "rdp 4233, rlp 8297" ] ||
  fail "get samples.random_particles"
[ "$("$build/study-plan" get "$root/studies/paper.toml" samples.random_particles)" = "rdp 35201, rlp 35201" ] ||
  fail "get samples.random_particles of one number"
echo "each random packing its own sample"
