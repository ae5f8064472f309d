# Test tiers (labels): unit = pure functions (law, wave analysis, stiffness matrix); liggghts = short LIGGGHTS runs against closed forms and
# stock models; bad_input = errors that name the problem; preparation = sample states; wave = wave runs and
# postprocessors; stability = critical time step; study = long runs, not in the default suite.
find_package(GTest REQUIRED)

add_executable(test_rough_law unit/test_rough_law.cpp)
target_link_libraries(test_rough_law PRIVATE liggghts_rough_lib GTest::gtest_main)
target_compile_options(test_rough_law PRIVATE -Wall -Wextra)
add_test(NAME unit.rough_law COMMAND test_rough_law)
set_tests_properties(unit.rough_law PROPERTIES LABELS unit)

add_executable(test_wave unit/test_wave.cpp)
target_link_libraries(test_wave PRIVATE liggghts_rough_lib GTest::gtest_main)
target_compile_options(test_wave PRIVATE -Wall -Wextra)
add_test(NAME unit.wave COMMAND test_wave)
set_tests_properties(unit.wave PROPERTIES LABELS unit)

add_executable(test_stress_exponents unit/test_stress_exponents.cpp)
target_link_libraries(test_stress_exponents PRIVATE liggghts_rough_lib Eigen3::Eigen GTest::gtest_main)
target_compile_options(test_stress_exponents PRIVATE -Wall -Wextra)
add_test(NAME unit.stress_exponents COMMAND test_stress_exponents)
set_tests_properties(unit.stress_exponents PROPERTIES LABELS unit)

add_executable(test_gradation unit/test_gradation.cpp)
target_link_libraries(test_gradation PRIVATE liggghts_rough_lib GTest::gtest_main)
target_compile_options(test_gradation PRIVATE -Wall -Wextra)
add_test(NAME unit.gradation COMMAND test_gradation)
set_tests_properties(unit.gradation PROPERTIES LABELS unit)

add_executable(test_roughness_types unit/test_roughness_types.cpp)
target_link_libraries(test_roughness_types PRIVATE liggghts_rough_lib GTest::gtest_main)
target_compile_options(test_roughness_types PRIVATE -Wall -Wextra)
add_test(NAME unit.roughness_types COMMAND test_roughness_types)
set_tests_properties(unit.roughness_types PROPERTIES LABELS unit)

add_executable(test_critical_timestep unit/test_critical_timestep.cpp)
target_link_libraries(test_critical_timestep PRIVATE liggghts_rough_lib Eigen3::Eigen GTest::gtest_main)
target_compile_options(test_critical_timestep PRIVATE -Wall -Wextra)
add_test(NAME unit.critical_timestep COMMAND test_critical_timestep)
set_tests_properties(unit.critical_timestep PROPERTIES LABELS unit)

set(DECKS ${CMAKE_SOURCE_DIR}/decks)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(IN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/run_in_dir.sh)
set(EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(LIGGGHTS_ROUGH $<TARGET_FILE:liggghts-rough>)
set(ROUGH_LAW $<TARGET_FILE:rough-law>)
# The paper's material for the decks run by hand (written from studies/paper.toml at build time).
set(PAPER_MATERIAL ${CMAKE_BINARY_DIR}/paper_material.liggghts)

# rough-law's --partner for a deck partner: sphere, or wall for wall_primitive / wall_mesh.
function(law_partner_of partner out)
  if(partner STREQUAL sphere)
    set(${out} sphere PARENT_SCOPE)
  else()
    set(${out} wall PARENT_SCOPE)
  endif()
endfunction()

# A LIGGGHTS run (fixture NAME) and the check that reads its output (test NAME).
function(liggghts_case name run_command check_command)
  add_test(NAME ${name}.run COMMAND ${IN_DIR} ${WORK}/${name} ${run_command})
  add_test(NAME ${name} COMMAND ${IN_DIR} ${WORK}/${name} ${check_command})
  set_tests_properties(${name}.run PROPERTIES FIXTURES_SETUP ${name} LABELS liggghts)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name} LABELS liggghts)
endfunction()

# A contact deck of decks/ run by liggghts-rough with `-var` pairs (a ;-list), checked by rough-law ARGN.
function(contact_case name deck deck_vars)
  liggghts_case(${name}
    "${LIGGGHTS_ROUGH};-in;${DECKS}/tests/${deck};-log;run.log;-var;deckdir;${DECKS};-var;material;${PAPER_MATERIAL};${deck_vars}"
    "${ROUGH_LAW};${ARGN}")
endfunction()

# The same against each partner of the contact decks (sphere, wall_primitive, wall_mesh): the deck gets
# `-var partner P`, rough-law `--partner sphere|wall`.
function(partner_cases name deck partners deck_vars)
  foreach(partner ${partners})
    law_partner_of(${partner} law_partner)
    contact_case(${name}.${partner} ${deck} "-var;partner;${partner};${deck_vars}" ${ARGN} --partner ${law_partner})
  endforeach()
endfunction()

# --- Normal force through LIGGGHTS against the law, at 60 overlaps spanning all three stages.
# delta_max = 1e-4 m reaches the hertzian stage of S_q = 1 um (delta_T2 = 34.6 um for S_q* = 1.41 um).
partner_cases(liggghts.normal_force contact_normal_sweep.liggghts "sphere;wall_primitive;wall_mesh"
    "-var;S_q;1e-6;-var;delta_max;1e-4;-var;out;forces.txt"
    check-normal --S_q 1e-6 --file forces.txt)
contact_case(liggghts.normal_force.smooth_is_hertz contact_normal_sweep.liggghts
    "-var;S_q;0;-var;out;forces.txt"
    check-normal --S_q 0 --stages-required 1 --file forces.txt)
contact_case(liggghts.normal_force.cavarretta contact_normal_sweep.liggghts
    "-var;normal;rough/cavarretta;-var;cavarretta_delta_2;2e-6;-var;delta_max;1e-4;-var;out;forces.txt"
    check-normal --S_q 1e-6 --model rough/cavarretta --cavarretta-delta-2 2e-6 --stages-required 2 --file forces.txt)

# The offset coefficients are properties: delta_1 = 0.5 S_q*, delta_2 = 2 S_q* instead of 0.82, 1.24.
contact_case(liggghts.normal_force.offset_coefficients contact_normal_sweep.liggghts
    "-var;k1;0.5;-var;k2;2.0;-var;delta_max;1e-4;-var;out;forces.txt"
    check-normal --S_q 1e-6 --k1 0.5 --k2 2.0 --file forces.txt)
add_test(NAME liggghts.normal_force.offset_coefficients_matter COMMAND ${EXPECT_ERROR} "outside" ${IN_DIR} ${WORK}/liggghts.normal_force.offset_coefficients
  ${ROUGH_LAW} check-normal --S_q 1e-6 --file forces.txt)
set_tests_properties(liggghts.normal_force.offset_coefficients_matter PROPERTIES FIXTURES_REQUIRED liggghts.normal_force.offset_coefficients LABELS liggghts)

# --- Viscous normal damping: off by default (a moving probe still sees the elastic law), and when asked
# for it adds 2 z sqrt(m_eff k_N) v at approach speed v.
contact_case(liggghts.normal_force.moving_probe_undamped_by_default contact_normal_sweep.liggghts
    "-var;v_approach;0.01;-var;delta_max;1e-4;-var;out;forces.txt"
    check-normal --S_q 1e-6 --file forces.txt)
partner_cases(liggghts.normal_force.damped contact_normal_sweep.liggghts "sphere;wall_primitive"
    "-var;v_approach;0.01;-var;model_settings;normalDampingRatio 0.3;-var;delta_max;1e-4;-var;out;forces.txt"
    check-normal --S_q 1e-6 --damping-ratio 0.3 --approach-speed 0.01 --file forces.txt)

# --- Tangential: k_T/k_N = 2(1-nu)/(2-nu) while sticking, mu N when sliding (asperity stage, S_q = 1 um).
partner_cases(liggghts.tangential contact_tangential_shear.liggghts "sphere;wall_primitive;wall_mesh"
    "-var;out;shear.txt"
    check-tangential --S_q 1e-6 --mu 0.2 --file shear.txt)
# Hertzian stage: smooth spheres at 5 um overlap.
contact_case(liggghts.tangential.smooth_hertzian contact_tangential_shear.liggghts
    "-var;S_q;0;-var;delta;5e-6;-var;v_shear;0.1;-var;out;shear.txt"
    check-tangential --S_q 0 --mu 0.2 --file shear.txt)

# --- The tangential forms (law.tangential_form): sheared, then pressed along the normal. Incremental
# (`rough`) keeps F_T = k_T(delta_0) s; total (`history`) follows k_T(delta) s, Eq. 15 of the tangent k_N.
partner_cases(liggghts.tangential_form.incremental contact_tangential_reload.liggghts "sphere;wall_primitive;wall_mesh"
    "-var;tangential;rough;-var;out;reload.txt"
    check-tangential-reload --S_q 1e-6 --mu 0.2 --form incremental --file reload.txt)
partner_cases(liggghts.tangential_form.total contact_tangential_reload.liggghts "sphere;wall_primitive;wall_mesh"
    "-var;tangential;history;-var;out;reload.txt"
    check-tangential-reload --S_q 1e-6 --mu 0.2 --form total --file reload.txt)
# ... and the check tells them apart: each table fails the other form's expectation.
foreach(form incremental total)
  if(form STREQUAL incremental)
    set(other total)
  else()
    set(other incremental)
  endif()
  add_test(NAME liggghts.tangential_form.${form}_is_not_${other} COMMAND ${EXPECT_ERROR} "F_T,${other} - 1. = ([1-9]|0[.][1-9])" ${IN_DIR}
    ${WORK}/liggghts.tangential_form.${form}.sphere ${ROUGH_LAW} check-tangential-reload --S_q 1e-6 --mu 0.2 --form ${other} --file reload.txt)
  set_tests_properties(liggghts.tangential_form.${form}_is_not_${other} PROPERTIES
    FIXTURES_REQUIRED liggghts.tangential_form.${form}.sphere LABELS liggghts)
endforeach()

add_subdirectory(liggghts)

# --- The executable lists the models; the library also works LD_PRELOADed into the stock liggghts.
add_test(NAME liggghts.help_lists_rough_models COMMAND ${LIGGGHTS_ROUGH} -h)
set_tests_properties(liggghts.help_lists_rough_models PROPERTIES LABELS liggghts
  PASS_REGULAR_EXPRESSION "normal: rough, rough/cavarretta; tangential: rough.*model rough tangential rough cohesion off")
liggghts_case(liggghts.ld_preload_into_stock
  "env;LD_PRELOAD=$<TARGET_FILE:liggghts_rough_models>;${LIGGGHTS_STOCK_EXECUTABLE};-in;${DECKS}/tests/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;material;${PAPER_MATERIAL};-var;delta_max;1e-4;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;1e-6;--file;forces.txt")

# The states the later tiers start from (fixtures of tests/preparation/).
set(FCC_DIR ${WORK}/preparation.fcc)
set(FCC_MPI_DIR ${WORK}/preparation.fcc_mpi)
set(RDP_DIR ${WORK}/preparation.rdp_small)
set(RLP_DIR ${WORK}/preparation.rlp_small)
add_subdirectory(preparation)
add_subdirectory(wave)
add_subdirectory(study_file)
add_subdirectory(view)

add_subdirectory(stability)
add_subdirectory(fuzz)

# The benchmarks' comparison tools on made-up results whose differences are known by construction.
add_test(NAME bench_tools.fit_compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/fit_compare.sh ${CMAKE_BINARY_DIR} ${WORK}/bench_tools.fit_compare)
set_tests_properties(bench_tools.fit_compare PROPERTIES LABELS unit)
add_test(NAME bench_tools.bench_figures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_figures.sh ${CMAKE_BINARY_DIR} ${WORK}/bench_tools.bench_figures)
set_tests_properties(bench_tools.bench_figures PROPERTIES LABELS unit)
