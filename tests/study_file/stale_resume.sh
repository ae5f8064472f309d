#!/usr/bin/env bash
# stale_resume.sh BUILD WORK FCC_DIR RLP_DIR: a result is reused only when it was made from the same
# inputs. Each case of the issue "Studies as data" (a changed input used to return an old answer, or an
# output overwrote a state) now redoes, refuses with what differs, or reports, and never returns the old
# answer. FCC_DIR: 40-layer FCC states (S_q 0 and 1e-6 at 1e5 Pa); RLP_DIR: a 500-sphere RLP path.
set -euo pipefail
build=$1; work=$2; fcc=$3; rlp=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
expect=$root/tests/expect_error.sh
export LIGGGHTS_ROUGH_BUILD=$build
W=$root/scripts/wave.sh
rm -rf "$work"; mkdir -p "$work/states"
cd "$work"
cp "$fcc"/fcc_Sq0_sigma1e5.* "$fcc"/fcc_Sq1e-6_sigma1e5.* states/
s0=states/fcc_Sq0_sigma1e5; s1=states/fcc_Sq1e-6_sigma1e5
checks=0; ok() { checks=$((checks + 1)); echo "ok: $*"; }

echo "== 1. wave.sh rerun into a finished --out with another --dt: refused, the old result untouched"
bash "$W" --state $s0 --out w/a --dt 2e-8 --vtk-dt 2e-5 > /dev/null
before=$(cksum < w/a.velocity.csv)
"$expect" 'wave.time_step: "2e-8" -> "4e-8"' bash "$W" --state $s0 --out w/a --dt 4e-8 --vtk-dt 2e-5
[ "$(cksum < w/a.velocity.csv)" = "$before" ] && ok "refused, velocity.csv unchanged"
bash "$W" --state $s0 --out w/a --dt 2e-8 --vtk-dt 2e-5 > kept.txt
grep -q "^kept   w/a" kept.txt && ok "the same inputs keep the run"

echo "== 2. another --state into the same --out: refused, naming the state's digest"
"$expect" 'state.digest: ' bash "$W" --state $s1 --out w/a --dt 2e-8 --vtk-dt 2e-5
ok "another state refused"

echo "== 3. --replace redoes it; no file of the old run survives (snapshots included)"
touch w/a_999999999.vtu w/a_boundingBox_999999999.vtr
bash "$W" --state $s0 --out w/a --dt 4e-8 --vtk-dt 4e-5 --replace > /dev/null
[ ! -e w/a_999999999.vtu ] && [ ! -e w/a_boundingBox_999999999.vtr ] && ok "old snapshots removed"
grep -q '^time_step = .4e-8.' w/a.manifest.toml && ok "the manifest records the new step"
[ "$(cksum < w/a.velocity.csv)" != "$before" ] && ok "a new result"

echo "== 4. vtk-series refuses a snapshot that is not of this run"
first=$(ls w/a_*.vtu | head -1)
cp "$first" w/a_999999999.vtu
"$expect" "a_999999999.vtu: snapshot at t = .* outside this run's" "$build/vtk-series" --run w/a
rm w/a_999999999.vtu
"$build/vtk-series" --run w/a > /dev/null && ok "stray snapshot refused, the run's own indexed"

echo "== 5. --out equal to --state: refused, the state untouched"
state_sum=$(cat $s0.walls.txt $s0.log $s0.manifest.toml | cksum)
"$expect" "is the state itself" bash "$W" --state $s0 --out $s0
"$expect" "is the state itself" bash "$W" --state $s0 --out states/../states/fcc_Sq0_sigma1e5
[ "$(cat $s0.walls.txt $s0.log $s0.manifest.toml | cksum)" = "$state_sum" ] && ok "state intact"

echo "== 6. a flag that repeats what the state knows must agree with it"
"$expect" "sigma 1e7 differs from the state's 100000" bash "$W" --state $s0 --sigma 1e7 --out w/b
"$expect" "packing random differs from the state's fcc" bash "$W" --state $s0 --packing random --out w/b
ok "repeated flags checked"

echo "== 7. prepare-fcc.sh --layers-z 80 into a folder of 40-layer states: refused, naming the layers"
"$expect" 'sample.layers: \[4, 4, 40\] -> \[4, 4, 80\]' bash "$root/scripts/prepare-fcc.sh" --out states --S_q 0 --sigma 1e5 --layers-z 80
ok "80 layers refused beside 40"

echo "== 8. study.sh --layers-z 80 into a folder of a 40-layer study: refused, naming the key"
bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out st --S_q 0 --sigma 1e5 --dt 2e-8 --vtk-dt 0 > st.txt
"$expect" 'samples.fcc_layers: \[4, 4, 40\] -> \[4, 4, 80\]' \
  bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out st --S_q 0 --sigma 1e5 --dt 2e-8 --vtk-dt 0 --layers-z 80
ok "another study refused"

echo "== 9. study.sh into a folder that is not a study's: refused, its files untouched"
mkdir other; echo mine > other/results.csv
"$expect" "not empty and holds no study.toml" bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out other --S_q 0 --sigma 1e5
[ "$(cat other/results.csv)" = mine ] && ok "user's folder untouched"

echo "== 10. the report and results hold the study's own waves only"
cp st/waves/fcc_Sq0_sigma1e5.velocity.csv st/waves/stray_Sq0_sigma1e5.velocity.csv
bash "$root/scripts/study.sh" "$root/studies/main-job.toml" --out st --S_q 0 --sigma 1e5 --dt 2e-8 --vtk-dt 0 > st2.txt
grep -q "kept   st/waves/fcc_Sq0_sigma1e5" st2.txt && ! grep -q stray st/report.md st/results.csv && ok "stray wave not picked up"

echo "== 11. prepare-random.sh --n 2000 into a folder of 500-sphere states: refused, naming the size"
cp -r "$rlp" rlp
"$expect" 'sample.particles: 500 -> 2000' bash "$root/scripts/prepare-random.sh" --packing rlp --n 2000 --S_q 0 --sigma 1e5 --out rlp
bash "$root/scripts/prepare-random.sh" --packing rlp --n 500 --S_q 0 --sigma 1e5 --out rlp | grep -c "kept" | grep -qx 2 && ok "500 refused as 2000, kept as 500"

echo "== 12. an unfinished run (killed: inputs, no manifest) is redone, not kept"
mv w/a.manifest.toml w/a.inputs.toml
bash "$W" --state $s0 --out w/a --dt 4e-8 --vtk-dt 0 > redo.txt
grep -q "^wave   w/a" redo.txt && [ -f w/a.manifest.toml ] && [ -z "$(ls w/a_*.vt? 2>/dev/null)" ] && ok "redone from scratch, no snapshot left"

echo "== 13. files of that name that this workflow did not make: refused"
echo "someone's" > w/c.velocity.csv
"$expect" "not made by this workflow" bash "$W" --state $s0 --out w/c
[ "$(cat w/c.velocity.csv)" = "someone's" ] && ok "foreign files untouched"
echo "$checks checks passed"
[ "$checks" -eq 16 ]
