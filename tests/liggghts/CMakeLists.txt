# LIGGGHTS-level tests that compare against stock models and check input errors.
set(LATTICE ${DECKS}/tests/lattice_perturbed_fcc.liggghts)
set(COMPARE $<TARGET_FILE:compare-dumps>)
set(LAT_DIR ${WORK}/liggghts.lattice_vs_stock)

# --- A 108-sphere periodic FCC lattice with random initial velocities, 2000 undamped steps; velocities
# at the end compared with stock hertz + history (S_q = 0, coefficientRestitution = 1: no damping).
#  * rough + history against hertz + history: the same Hertz force and, by Eq. 15 for one material,
#    the same k_T as stock's Mindlin 8 G* sqrt(R delta); both use the total stored displacement, so
#    they must agree to rounding (measured 6e-12 of v_0; held at 1e-9).
#  * rough + rough against hertz + history: the tangential forms differ by int s dk_T, which vanishes
#    while normal forces do not change and grows with the perturbation amplitude squared. Measured
#    1.8e-6, 1.7e-5 of v_0 at v_0 = 1e-5, 1e-4 m/s; held below 1e-4 of v_0 at both and the ratio
#    (first-order growth relative to v_0) between 5 and 20.
#  * with mu = 0 there is no tangential force: rough + rough equals hertz + history to rounding. The
#    frictionless lattice amplifies rounding differences (3e-15 in N) chaotically, 7.5e-12, 3.7e-10,
#    7.0e-9 of v_0 after 500, 1000, 2000 steps, so it is compared after 500 steps.
set(runs "")
foreach(spec "rough;rough;1e-4;0.2;2000" "rough;history;1e-4;0.2;2000" "hertz;history;1e-4;0.2;2000"
             "rough;rough;1e-5;0.2;2000" "hertz;history;1e-5;0.2;2000" "rough;rough;1e-4;0;500" "hertz;history;1e-4;0;500")
  list(GET spec 0 n)
  list(GET spec 1 t)
  list(GET spec 2 v)
  list(GET spec 3 mu)
  list(GET spec 4 steps)
  set(id ${n}_${t}_${v}_mu${mu})
  add_test(NAME liggghts.lattice_vs_stock.run.${id}
    COMMAND ${IN_DIR} ${LAT_DIR} ${LIGGGHTS_ROUGH} -in ${LATTICE} -log ${id}.log -var material ${PAPER_MATERIAL} -var normal ${n} -var tangential ${t}
            -var v_0 ${v} -var mu ${mu} -var steps ${steps} -var out ${id}.dump)
  set_tests_properties(liggghts.lattice_vs_stock.run.${id} PROPERTIES FIXTURES_SETUP lattice_vs_stock LABELS liggghts)
endforeach()
function(lattice_check name a b scale tol)
  add_test(NAME liggghts.lattice_vs_stock.${name}
    COMMAND ${IN_DIR} ${LAT_DIR} ${COMPARE} --a ${a}.dump --b ${b}.dump --columns vx,vy,vz --scale ${scale} --tolerance ${tol})
  set_tests_properties(liggghts.lattice_vs_stock.${name} PROPERTIES FIXTURES_REQUIRED lattice_vs_stock LABELS liggghts)
endfunction()
lattice_check(rough_history_equals_hertz_history rough_history_1e-4_mu0.2 hertz_history_1e-4_mu0.2 1e-4 1e-9)
lattice_check(frictionless_rough_equals_hertz rough_rough_1e-4_mu0 hertz_history_1e-4_mu0 1e-4 1e-9)
lattice_check(incremental_close_to_total_v1e-4 rough_rough_1e-4_mu0.2 hertz_history_1e-4_mu0.2 1e-4 1e-4)
lattice_check(incremental_close_to_total_v1e-5 rough_rough_1e-5_mu0.2 hertz_history_1e-5_mu0.2 1e-5 1e-4)
add_test(NAME liggghts.lattice_vs_stock.difference_grows_with_amplitude
  COMMAND ${IN_DIR} ${LAT_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/amplitude_scaling.sh ${COMPARE})
set_tests_properties(liggghts.lattice_vs_stock.difference_grows_with_amplitude PROPERTIES FIXTURES_REQUIRED lattice_vs_stock LABELS liggghts)

# --- Bad input: each stops with a LIGGGHTS error naming the problem, and a non-zero exit.
set(VALIDATION ${DECKS}/tests/input_validation.liggghts)
function(bad_input name regex)
  add_test(NAME bad_input.${name}
    COMMAND ${IN_DIR} ${WORK}/bad_input.${name} ${EXPECT_ERROR} "${regex}" ${LIGGGHTS_ROUGH} -in ${VALIDATION} -log none -var material ${PAPER_MATERIAL} ${ARGN})
  set_tests_properties(bad_input.${name} PROPERTIES LABELS "liggghts;bad_input")
endfunction()
bad_input(negative_roughness "surfaceRoughness of type 2 is -5e-07 m; it must be finite and >= 0" -var roughness_values "1e-6 -5e-7")
bad_input(huge_roughness "surfaceRoughness of type 2 is 1.3e\\+154 m; it must be finite and >= 0 m \\(and at most 1 m\\)" -var roughness_values "1e-6 1.3e154")
bad_input(negative_friction "coefficientFriction of types 1-1 is -0.5.*must be a finite number >= 0" -var friction "-0.5 -0.5 -0.5 -0.5")
bad_input(missing_roughness "missing per-type roughness.*surfaceRoughness" -var roughness_property surfaceRoughnes)
bad_input(too_few_roughness_values "surfaceRoughness has 1 values but there are 2 atom types" -var roughness_values 1e-6)
bad_input(too_many_roughness_values "surfaceRoughness has 3 values but there are 2 atom types" -var roughness_values "1e-6 1e-6 1e-6")
bad_input(unknown_normal_model "ERROR: Invalid model specified" -var normal rogh)
bad_input(unknown_tangential_model "ERROR: Invalid model specified" -var tangential rogh)
bad_input(rough_tangential_with_hertz "combination 'model hertz tangential rough.*is not available.*tangent normal stiffness" -var normal hertz)
bad_input(unregistered_combination "combination 'model rough tangential rough cohesion off rolling_friction cdt surface default' is not available" -var extra_models "rolling_friction cdt")
bad_input(negative_damping "normalDampingRatio must be a finite number >= 0" -var model_settings "normalDampingRatio -1")
bad_input(damping_not_a_number "normalDampingRatio 'abc' is not a number" -var model_settings "normalDampingRatio abc")
bad_input(damping_with_trailing_text "normalDampingRatio '0.3xyz' is not a number" -var model_settings "normalDampingRatio 0.3xyz")
bad_input(damping_without_value "normalDampingRatio has no value" -var model_settings "normalDampingRatio")
bad_input(per_type_delta_1_coefficient "roughnessDelta1Coefficient must be one value for all types.*given as vector or peratomtype" -var coefficient_fix roughnessDelta1Coefficient -var coefficient_style peratomtype -var coefficient_values "0.8 0.9")
bad_input(per_type_pair_delta_2_coefficient "roughnessDelta2Coefficient must be one value for all types.*given as matrix or peratomtypepair" -var coefficient_fix roughnessDelta2Coefficient -var coefficient_style peratomtypepair -var coefficient_values "2 1.2 1.2 1.2 1.2")
bad_input(cavarretta_without_delta_2 "rough/cavarretta: missing 'fix ID all property/global cavarrettaDelta2" -var normal rough/cavarretta)
bad_input(negative_cavarretta_delta_2 "cavarrettaDelta2 must be >= 0" -var normal rough/cavarretta -var cavarretta_fix cavarrettaDelta2 -var cavarretta_delta_2 -1e-6)
# The deck itself is valid: the good case must run (so the bad cases fail for their own reason).
add_test(NAME bad_input.valid_reference_runs COMMAND ${IN_DIR} ${WORK}/bad_input.valid ${LIGGGHTS_ROUGH} -in ${VALIDATION} -log none -var material ${PAPER_MATERIAL})
set_tests_properties(bad_input.valid_reference_runs PROPERTIES LABELS "liggghts;bad_input" PASS_REGULAR_EXPRESSION "normal force on sphere 2: 0.1427")
# ... and with the settings the checks above read given correctly (a number after normalDampingRatio,
# the coefficient as a scalar): at rest the damping adds nothing and 0.82 is the default k1.
add_test(NAME bad_input.valid_settings_run COMMAND ${IN_DIR} ${WORK}/bad_input.valid_settings ${LIGGGHTS_ROUGH} -in ${VALIDATION} -log none -var material ${PAPER_MATERIAL} -var model_settings "normalDampingRatio 0.3" -var coefficient_fix roughnessDelta1Coefficient)
set_tests_properties(bad_input.valid_settings_run PROPERTIES LABELS "liggghts;bad_input" PASS_REGULAR_EXPRESSION "normal force on sphere 2: 0.1427")
