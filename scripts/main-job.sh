#!/usr/bin/env bash
# The main job (README quick start): installs what is missing, builds, and runs the contact demo:
# the rough normal law through LIGGGHTS (sphere-sphere and sphere-wall, S_q = 0, 0.5, 1 um) printed
# against the analytic law of contact_models/rough_law.h, and the tangential stiffness ratio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh"
bin=$root/build
decks=$root/decks
work=$root/build/main-job
mkdir -p "$work" && cd "$work"
run() { "$bin/liggghts-rough" -log "$1.log" -echo none -in "$2" -var deckdir "$decks" "${@:3}" > "$1.screen" 2>&1 ||
        { echo "LIGGGHTS failed, see $work/$1.log"; tail -5 "$1.screen"; exit 1; }; }
for S_q in 0 0.5e-6 1e-6; do
  for partner in sphere wall_primitive; do
    law_partner=sphere; [ "$partner" = sphere ] || law_partner=wall
    echo "== normal force, S_q = $S_q m per surface, partner: $partner (paper's material, D = 2.54 mm)"
    run "normal_${S_q}_${partner}" "$decks/contact_normal_sweep.liggghts" -var S_q "$S_q" -var partner "$partner" \
        -var delta_max 1e-4 -var n_points 25 -var out "normal_${S_q}_${partner}.txt"
    stages=3; [ "$S_q" = 0 ] && stages=1
    "$bin/rough-law" check-normal --S_q "$S_q" --partner "$law_partner" --file "normal_${S_q}_${partner}.txt" \
        --stages-required "$stages" --show-every 4
  done
  "$bin/rough-law" stages --S_q "$S_q" | sed 's/^/   law: /'
done
echo "== tangential: shear at constant overlap 1 um, S_q = 1 um, mu = 0.2"
run tangential "$decks/contact_tangential_shear.liggghts" -var out tangential.txt
"$bin/rough-law" check-tangential --S_q 1e-6 --mu 0.2 --file tangential.txt
echo "Files in $work"
