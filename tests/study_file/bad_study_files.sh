#!/usr/bin/env bash
# bad_study_files.sh BUILD WORK: every kind of bad study file is refused by the planner before anything
# runs, with the file, the line and the key in the message; the study driver refuses it before it makes
# any folder. Each case edits one line of studies/main-job.toml.
set -euo pipefail
build=$1; work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
expect=$root/tests/expect_error.sh
good=$root/studies/main-job.toml
rm -rf "$work"; mkdir -p "$work"
n=0
# case NAME SED_SCRIPT REGEX: the study made by SED_SCRIPT from the good one must fail with REGEX
case_of() {
  local name=$1 script=$2 regex=$3 file=$work/$1.toml
  sed -E "$script" "$good" > "$file"
  cmp -s "$file" "$good" && { echo "case $name: the edit changed nothing"; exit 1; }
  echo "-- $name"
  "$expect" "$regex" "$build/study-plan" check "$file"
  n=$((n + 1))
}
f='.*/'  # the file's path in the message ends with its name
case_of typo_key 's/^shear_modulus/shear_modulous/' "${f}typo_key.toml:[0-9]+: unknown key 'material.shear_modulous'"
case_of unknown_table 's/^\[walls\]/[wall]/' "${f}unknown_table.toml:[0-9]+: unknown table \[wall\]"
case_of wrong_type 's/^density = .*/density = "heavy"/' "${f}wrong_type.toml:[0-9]+: key 'material.density': must be a number, got a string"
case_of missing_key '/^density/d' "${f}missing_key.toml:[0-9]+: key 'material.density': missing"
case_of zero_modulus 's/^shear_modulus = .*/shear_modulus = 0.0/' "key 'material.shear_modulus'"
case_of negative_modulus 's/^shear_modulus = .*/shear_modulus = -1e9/' "key 'material.shear_modulus'.*outside"
case_of poisson_half 's/^poisson_ratio = .*/poisson_ratio = 0.5/' "${f}poisson_half.toml:[0-9]+: key 'material.poisson_ratio': 0.5 is outside \(-1, 0.5\)"
case_of poisson_below 's/^poisson_ratio = .*/poisson_ratio = -1.0/' "key 'material.poisson_ratio': -1 is outside"
case_of negative_roughness 's/^roughness = \[0, 1e-6\]/roughness = [0, -1e-6]/' "${f}negative_roughness.toml:[0-9]+: key 'particles.roughness': -1e-06 is outside \[0, D/10\]"
case_of huge_roughness 's/^roughness = \[0, 1e-6\]/roughness = [0, 1.3e154]/' "key 'particles.roughness': 1.3e\+154 is outside"
case_of zero_stress 's/^mean = .*/mean = [0, 1e6]/' "key 'stress.mean': 0 Pa is outside"
case_of impossible_stress 's/^mean = .*/mean = [1e5, 1e12]/' "key 'stress.mean': 1e\+12 Pa is outside \(0, G_p/100\]"
case_of falling_stress 's/^mean = .*/mean = [1e6, 1e5]/' "key 'stress.mean': stresses must rise"
case_of unresolved_frequency 's/^time_step = .*/time_step = 5e-6/' "key 'wave.time_step': 5e-06 s resolves the period 1/f = 5e-05 s with fewer than 20 steps"
case_of unknown_packing 's/^packings = .*/packings = ["fcc", "hex"]/' "key 'samples.packings': each entry must be"
case_of unknown_kind 's/^kind = .*/kind = "Love"/' "key 'wave.kind': 'Love' is not one of 'P', 'S'"
case_of bad_walls 's/^roughness = "particles"/roughness = "rough"/' "key 'walls.roughness': 'rough' is neither"
case_of not_square 's/^fcc_layers = .*/fcc_layers = [4, 5, 40]/' "key 'samples.fcc_layers': the lattice is square"
case_of integer_layers 's/^fcc_layers = .*/fcc_layers = [4, 4, 40.5]/' "key 'samples.fcc_layers': each entry must be an integer"
case_of not_toml 's/^\[particles\]/[particles/' "${f}not_toml.toml:[0-9]+: not valid TOML"
case_of time_step_word 's/^time_step = .*/time_step = "fast"/' "key 'wave.time_step': 'fast' is neither \"auto\" nor a number"
case_of empty_list 's/^roughness = \[0, 1e-6\]/roughness = []/' "key 'particles.roughness': must not be empty"
case_of fraction_too_large 's/^time_step = .*/time_step = "auto"\ncritical_fraction = 1.0/' "${f}fraction_too_large.toml:[0-9]+: key 'wave.critical_fraction': 1 is outside \[0.01, 0.9\]"
case_of fraction_packing 's/^time_step = .*/time_step = "auto"\ncritical_fraction = { fcc = 0.25, hcp = 0.5 }/' "key 'wave.critical_fraction': 'hcp' is not a packing"
case_of speed_bound_low 's/^time_step = .*/time_step = "auto"\nspeed_bound = 0.05/' "${f}speed_bound_low.toml:[0-9]+: key 'wave.speed_bound': 0.05 is outside \[0.1, 1\]"
case_of speed_bound_packing 's/^time_step = .*/time_step = "auto"\nspeed_bound = { rdp = 0.7, sand = 0.5 }/' "key 'wave.speed_bound': 'sand' is not a packing"
case_of fraction_word 's/^time_step = .*/time_step = "auto"\ncritical_fraction = "half"/' "key 'wave.critical_fraction': must be a number, got a string"
case_of shared_start_word 's/^fcc_layers = .*/fcc_layers = [4, 4, 40]\nshared_start = "yes"/' "key 'samples.shared_start': must be true, false, one of particles.roughness or a list of them \\(or a table of them per random packing\\), got a string"
case_of shared_start_last 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = 1e-6/' "key 'samples.shared_start': 1e-06 m is the last of particles.roughness: no path is listed after it"
case_of shared_start_twice 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = [1e-6, 0, 1e-6]/' "key 'samples.shared_start': 1e-06 m is listed twice"
case_of shared_start_alone 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = { rdp = true, rlp = [1e-6] }/' "key 'samples.shared_start.rlp': a list names the roughness whose start is shared, then at least one"
case_of shared_start_unlisted 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = { rdp = true, rlp = 2e-7 }/' "key 'samples.shared_start.rlp': 2e-07 m is not one of particles.roughness"
case_of shared_start_fcc 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = { fcc = true, rdp = true, rlp = true }/' "${f}shared_start_fcc.toml:[0-9]+: key 'samples.shared_start': 'fcc' is not a random packing"
case_of shared_start_missing 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = { rdp = true }/' "${f}shared_start_missing.toml:[0-9]+: key 'samples.shared_start': the table has no entry for the packing 'rlp'"
case_of shared_start_entry 's/^packings = .*/packings = ["fcc", "rdp", "rlp"]\nrandom_particles = 500\nrandom_aspect = 10\nshared_start = { rdp = true, rlp = "no" }/' "${f}shared_start_entry.toml:[0-9]+: key 'samples.shared_start.rlp': must be true, false, one of particles.roughness or a list of them, got a string"
case_of duplicate_roughness 's/^roughness = \[0, 1e-6\]/roughness = [1e-6, 1e-6]/' "key 'particles.roughness': 1e-06 m is listed twice"
law() { echo "s/^\\[friction\\]/[law]\\n$1\\n\\n[friction]/"; }  # a [law] table before [friction]
case_of law_model_unknown "$(law 'model = "jkr"')" "${f}law_model_unknown.toml:[0-9]+: key 'law.model': 'jkr' is not one of 'rough', 'rough/cavarretta'"
case_of cavarretta_no_delta_2 "$(law 'model = "rough\/cavarretta"')" "key 'law.cavarretta_shape_length': missing: law.model = \"rough/cavarretta\" needs law.cavarretta_delta_2"
case_of cavarretta_half_eq8 "$(law 'model = "rough\/cavarretta"\nsurface_hardness = 1e9')" "${f}cavarretta_half_eq8.toml:[0-9]+: key 'law.cavarretta_shape_length': missing"
case_of cavarretta_negative_delta_2 "$(law 'model = "rough\/cavarretta"\ncavarretta_delta_2 = -1e-6')" "${f}cavarretta_negative_delta_2.toml:[0-9]+: key 'law.cavarretta_delta_2': -1e-06 is outside \[0, D/10\] m"
case_of cavarretta_both "$(law 'model = "rough\/cavarretta"\ncavarretta_delta_2 = 1e-6\nsurface_hardness = 1e9')" "key 'law.surface_hardness': give either law.cavarretta_delta_2 or the two parameters of Eq. 8"
case_of cavarretta_eq8_huge "$(law 'model = "rough\/cavarretta"\ncavarretta_shape_length = 1.0\nsurface_hardness = 1e12')" "key 'law.surface_hardness': Eq. 8 gives delta_2 = .* m, above D/10"
case_of cavarretta_coefficient "$(law 'model = "rough\/cavarretta"\ncavarretta_delta_2 = 1e-6\ndelta_1_coefficient = 0.82')" "key 'law.delta_1_coefficient': is not used by law.model = \"rough/cavarretta\""
case_of cavarretta_key_paper_law "$(law 'cavarretta_delta_2 = 1e-6')" "${f}cavarretta_key_paper_law.toml:[0-9]+: key 'law.cavarretta_delta_2': is read only with law.model = \"rough/cavarretta\""
case_of tangential_form_unknown "$(law 'tangential_form = "secant"')" "${f}tangential_form_unknown.toml:[0-9]+: key 'law.tangential_form': 'secant' is not one of 'incremental', 'total'"
case_of tangential_form_word "$(law 'tangential_form = true')" "key 'law.tangential_form': must be a string"
case_of roughness_cv_negative 's/^roughness = \[0, 1e-6\]/roughness = [0, 1e-6]\nroughness_cv = -0.1/' "${f}roughness_cv_negative.toml:[0-9]+: key 'particles.roughness_cv': -0.1 is outside \[0, 3\]"
case_of roughness_spread_fcc 's/^roughness = \[0, 1e-6\]/roughness = [0, 1e-6]\nroughness_cv = 0.3/' "key 'particles.roughness_cv': a spread of roughness needs random packings"
case_of ratios_one_number 's/^mean = \[1e5, 1e6\]/mean = [1e5, 1e6]\nratios = [0.5]/' "${f}ratios_one_number.toml:[0-9]+: key 'stress.ratios': must be \[sigma_x / sigma_z, sigma_y / sigma_z\]"
case_of ratios_negative 's/^mean = \[1e5, 1e6\]/mean = [1e5, 1e6]\nratios = [-0.5, 1]/' "${f}ratios_negative.toml:[0-9]+: key 'stress.ratios': -0.5 is outside \[0.2, 5\]"
case_of ratios_fcc_tensile 's/^mean = \[1e5, 1e6\]/mean = [1e5, 1e6]\nratios = [0.4, 1]/' "key 'stress.ratios': fcc: no positive in-layer force of the x rows carries sigma_x .*S_q = 0 m, mean 100000 Pa"
case_of ratios_above_modulus 's/^mean = \[1e5, 1e6\]/mean = [1e5, 2e8]\nratios = [1, 5]/' "key 'stress.ratios': sigma_y = 4.28571e\+08 Pa of the mean 2e\+08 Pa is above G_p/100"
case_of wave_kind_unknown 's/^kind = "S"/kind = ["S", "SH"]/' "${f}wave_kind_unknown.toml:[0-9]+: key 'wave.kind': 'SH' is not one of 'P', 'S', 'S_y'"
case_of wave_kind_twice 's/^kind = "S"/kind = ["S", "P", "S"]/' "key 'wave.kind': 'S' is listed twice"
case_of wave_kind_number 's/^kind = "S"/kind = 1/' "key 'wave.kind': must be a string \('S', 'S_y' or 'P'\), got an integer"
case_of gradation_and_diameter 's/^diameter = (.*)/diameter = \1\ngradation = [[2e-3, 0], [3e-3, 100]]/' "${f}gradation_and_diameter.toml:[0-9]+: key 'particles.diameter': give either particles.diameter or particles.gradation"
case_of gradation_fcc 's/^diameter = .*/gradation = [[2e-3, 0], [3e-3, 100]]/' "key 'particles.gradation': a gradation needs random packings"
case_of gradation_falling 's/^diameter = .*/gradation = [[3e-3, 0], [2e-3, 100]]/' "${f}gradation_falling.toml:[0-9]+: key 'particles.gradation': sieve 2: sizes must rise"
case_of gradation_not_full 's/^diameter = .*/gradation = [[2e-3, 0], [3e-3, 90]]/' "key 'particles.gradation': the largest sieve must pass 100 %"
case_of gradation_not_pair 's/^diameter = .*/gradation = [[2e-3, 0, 1], [3e-3, 100]]/' "key 'particles.gradation': each entry must be \[sieve size in m, percent passing by mass\]"
case_of gradation_accuracy_alone 's/^diameter = (.*)/diameter = \1\ngradation_accuracy = 2.0/' "key 'particles.gradation_accuracy': is read only with particles.gradation"
case_of roughness_accuracy_unreachable 's/^roughness = \[0, 1e-6\]/roughness = [0, 1e-6]\nroughness_cv = 1.0\nroughness_accuracy = 0.001/' "key 'particles.roughness_accuracy': a log-normal roughness of cv 1.0+ needs more than 64 types"
case_of preparation_step_large 's/^fcc_layers = .*/fcc_layers = [4, 4, 40]\npreparation_step = 0.3/' "${f}preparation_step_large.toml:[0-9]+: key 'samples.preparation_step': 0.3 is outside \[0.01, 0.2\]"
case_of compression_step_large 's/^fcc_layers = .*/fcc_layers = [4, 4, 40]\ncompression_step = 0.25/' "${f}compression_step_large.toml:[0-9]+: key 'samples.compression_step': 0.25 is outside \[0.01, 0.2\]"
case_of frictionless_end_unknown 's/^fcc_layers = .*/fcc_layers = [4, 4, 40]\nfrictionless_end = "when_convenient"/' "${f}frictionless_end_unknown.toml:[0-9]+: key 'samples.frictionless_end': 'when_convenient' is not one of 'at_least', 'held', 'reached'"
case_of reseat_time_long 's/^vtk_interval = .*/vtk_interval = "auto"\nreseat_time = 0.5/' "${f}reseat_time_long.toml:[0-9]+: key 'wave.reseat_time': 0.5 is outside \[1e-4, 1e-2\] s"
case_of reseat_damping_zero 's/^vtk_interval = .*/vtk_interval = "auto"\nreseat_damping_time = 0/' "${f}reseat_damping_zero.toml:[0-9]+: key 'wave.reseat_damping_time': 0 is outside \[1e-6, 1e-3\] s"
case_of reseat_damping_slow 's/^vtk_interval = .*/vtk_interval = "auto"\nreseat_time = 1e-3\nreseat_damping_time = 2e-4/' "${f}reseat_damping_slow.toml:[0-9]+: key 'wave.reseat_damping_time': 0.0002 s is more than a tenth of wave.reseat_time \(0.001 s\)"
case_of reseat_damping_slow_rlp 's/^vtk_interval = .*/vtk_interval = "auto"\nreseat_time = { rdp = 2e-3, rlp = 4e-3 }\nreseat_damping_time = { rlp = 5e-4 }/' "${f}reseat_damping_slow_rlp.toml:[0-9]+: key 'wave.reseat_damping_time': 0.0005 s is more than a tenth of wave.reseat_time \(0.004 s for rlp\)"
case_of reseat_time_packing 's/^vtk_interval = .*/vtk_interval = "auto"\nreseat_time = { rdp = 2e-3, rpl = 4e-3 }/' "${f}reseat_time_packing.toml:[0-9]+: key 'wave.reseat_time': 'rpl' is not a packing"
case_of remade_word 's/^packings = .*/&\nshared_start_remade = "no"/' "${f}remade_word.toml:[0-9]+: key 'samples.shared_start_remade': must be true or false, got a string"
case_of figures_word 's/^vtk_interval = .*/vtk_interval = "auto"\nfigures = "no"/' "${f}figures_word.toml:[0-9]+: key 'wave.figures': must be true or false, got a string"
case_of size_table_missing 's/^packings = .*/packings = ["fcc", "rdp"]\nrandom_particles = { rlp = 500 }\nrandom_aspect = 10/' "${f}size_table_missing.toml:[0-9]+: key 'samples.random_particles': the table has no entry for the packing 'rdp'"
case_of size_table_packing 's/^packings = .*/packings = ["fcc", "rdp"]\nrandom_particles = { rdp = 500, fcc = 10 }\nrandom_aspect = 10/' "${f}size_table_packing.toml:[0-9]+: key 'samples.random_particles': 'fcc' is not a random packing"
case_of aspect_table_range 's/^packings = .*/packings = ["fcc", "rlp"]\nrandom_particles = 500\nrandom_aspect = { rlp = 200 }/' "${f}aspect_table_range.toml:[0-9]+: key 'samples.random_aspect': 200 is outside \[0.5, 100\]"
case_of falling_frequency 's/^frequency = .*/frequency = [4e4, 2e4]/' "${f}falling_frequency.toml:[0-9]+: key 'wave.frequency': the frequencies of a sweep must rise, got 20000 after 40000"
case_of empty_frequency 's/^frequency = .*/frequency = []/' "key 'wave.frequency': must not be empty"
echo "-- the driver refuses a bad study before it makes anything"
"$expect" "unknown key 'material.shear_modulous'" env LIGGGHTS_ROUGH_BUILD="$build" bash "$root/scripts/study.sh" "$work/typo_key.toml" --out "$work/never"
[ ! -e "$work/never" ] || { echo "study.sh made $work/never for a bad study"; exit 1; }
"$expect" "no such file|cannot open|not valid TOML" "$build/study-plan" check "$work/none.toml"
echo "-- --set names its own mistakes, and the effective study is checked like a file"
"$expect" "--set 'law.tangential_form=total': 'total' is not a TOML value" "$build/study-plan" check "$good" --out "$work/set1" --set law.tangential_form=total
"$expect" "--set 'tangential_form=\"total\"': expected SECTION.KEY=VALUE" "$build/study-plan" check "$good" --out "$work/set2" --set 'tangential_form="total"'
"$expect" "unknown key 'law.tangentialform'.*after the command line's overrides" "$build/study-plan" check "$good" --out "$work/set3" --set 'law.tangentialform="total"'
echo "-- the good file passes"
"$build/study-plan" check "$good"
echo "$n bad study files refused"
