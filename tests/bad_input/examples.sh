#!/usr/bin/env bash
# examples.sh BUILD WORK RUN: the examples of the issue "Every input checked" that are not covered by the
# other bad-input scripts, one expectation each: a VTK snapshot with a negative point count, runs that
# would never end, out-of-range wave options refused before anything runs, and no shell behind a figure.
set -euo pipefail
build=$1; work=$2; run=$3
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd); expect=$here/../expect_error.sh
rm -rf "$work"; mkdir -p "$work"; cd "$work"
state=$(dirname "$run")/fcc_Sq0_sigma1e5
echo "-- a VTK snapshot whose NumberOfPoints is negative"
for f in wave.txt walls.txt line.dump; do cp "$run.$f" "neg.$f"; done
first=$(ls "$run"_*.vtu | head -1)
sed 's/NumberOfPoints="[0-9]*"/NumberOfPoints="-5"/' "$first" > "neg_${first##*_}"
"$expect" "NumberOfPoints '-5' is not a count" "$build/vtk-series" --run neg
echo "-- lattice-chain runs that would not end"
"$expect" "steps \(more than 2e8\)" "$build/lattice-chain" --sigma 1e5 --layers-z 40 --dt 1e-14 --out c
"$expect" "more than 1e7 records" "$build/lattice-chain" --sigma 1e5 --layers-z 40 --t-end 10 --dt 1e-7 --out c
echo "-- wave options out of range, refused before LIGGGHTS runs"
w=(env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/wave.sh" --state "$state" --out x)
"$expect" "--dt 0 is outside" "${w[@]}" --dt 0
"$expect" "--A 0 is outside" "${w[@]}" --A 0
"$expect" "--vtk-dt -1 is outside" "${w[@]}" --vtk-dt -1
"$expect" "--mu -0.5 is outside" "${w[@]}" --mu -0.5
[ ! -e x.log ] || { echo "LIGGGHTS ran for a refused option"; exit 1; }
echo "-- a figure's path is never handed to a shell"
cp "$run.wave.txt" p.wave.txt; cp "$run.walls.txt" p.walls.txt; cp "$run.line.dump" p.line.dump
"$build/wave-velocity" --run p --out "y'; touch INJECTED; echo '" > /dev/null || true
[ ! -e INJECTED ] && echo "no file INJECTED: the path was not run as a command"
echo "-- rows of a results table held against the study's waves (a table without a row count)"
# study.toml of the main job: fcc x S_q {0, 1e-6} x sigma' {1e5, 1e6}, 40 layers; the values are
# plausible numbers, only the rows' identities matter here.
cp "$root/studies/main-job.toml" study.toml
{
  echo "packing,S_q,sigma,layers,void_ratio,C_N,V_pp,V_dl,V_xc,cutoff_Hz"
  for S_q in 0 1e-06; do for sigma in 100000 1e+06; do
    echo "fcc,$S_q,$sigma,40,0.350021,12,300,301,300,150000"
  done; done
} > results.csv
"$build/g0-table" --results results.csv --out g0 --no-plot > /dev/null
echo "the complete table is read against the study.toml beside it"
sed '3d' results.csv > deleted.csv
"$expect" "deleted.csv: 3 rows, but the study .*study.toml has 4 waves.*a row is missing" "$build/g0-table" --results deleted.csv --study study.toml --out g0 --no-plot
sed '3p' results.csv > duplicated.csv
"$expect" "duplicated.csv: row 3 \(fcc, S_q = 0 m, sigma' = 1e\+06 Pa\) repeats row 2" "$build/g0-table" --results duplicated.csv --study study.toml --out g0 --no-plot
sed '3s/^fcc,0,1e+06/fcc,0,2e+06/' results.csv > foreign.csv
"$expect" "row 2 \(fcc, S_q = 0 m, sigma' = 2e\+06 Pa\) is not a wave of the study" "$build/g0-table" --results foreign.csv --study study.toml --out g0 --no-plot
sed '2s/,40,/,200,/' results.csv > layers.csv
"$expect" "row 1 .*column 'layers' is 200; the study .* has 40" "$build/g0-table" --results layers.csv --study study.toml --out g0 --no-plot
echo "-- a contact-force table with a row deleted (its count is in the state's summary)"
for f in forces.csv summary.csv manifest.toml; do cp "$state.$f" "fd.$f"; done
sed -i '5d' fd.forces.csv
"$expect" "fd.forces.csv: [0-9]+ contacts, but fd.summary.csv \(pair_contacts\) says" "$build/force-distribution" --states fd --labels fcc --S_q 1e-6 --out fd --no-plot
