# Studies as data (label study_file): bad study files refused with file, line and key; resume that never
# reuses a stale answer; a second material end to end; the material read from the study file moves V_S.
set(STUDY_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(STUDY_WORK ${WORK}/study_file)

add_test(NAME bad_input.study_files COMMAND ${STUDY_TESTS}/bad_study_files.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/bad)
set_tests_properties(bad_input.study_files PROPERTIES LABELS "bad_input;study_file")

# The FCC states of preparation.fcc (40 layers) and the 500-sphere RLP path of preparation.rlp_small.
add_test(NAME study_file.stale_resume COMMAND ${STUDY_TESTS}/stale_resume.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/resume ${FCC_DIR} ${RLP_DIR})
set_tests_properties(study_file.stale_resume PROPERTIES FIXTURES_REQUIRED "fcc_states;rlp_small" LABELS study_file)

add_test(NAME study_file.glass_ballotini COMMAND ${STUDY_TESTS}/glass_ballotini.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/glass)
set_tests_properties(study_file.glass_ballotini PROPERTIES LABELS "study_file;wave" TIMEOUT 3600)

add_test(NAME study_file.doubled_shear_modulus COMMAND ${STUDY_TESTS}/doubled_modulus.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/doubled)
set_tests_properties(study_file.doubled_shear_modulus PROPERTIES LABELS "study_file;wave")

add_test(NAME study_file.shared_start COMMAND ${STUDY_TESTS}/shared_start.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/shared_start)
set_tests_properties(study_file.shared_start PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.cavarretta COMMAND ${STUDY_TESTS}/cavarretta.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/cavarretta)
set_tests_properties(study_file.cavarretta PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.preparation_step COMMAND ${STUDY_TESTS}/preparation_step.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/preparation_step)
set_tests_properties(study_file.preparation_step PROPERTIES LABELS "study_file")

add_test(NAME study_file.compression_step COMMAND ${STUDY_TESTS}/compression_step.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/compression_step ${RDP_DIR}/rdp_sigma1e5)
set_tests_properties(study_file.compression_step PROPERTIES FIXTURES_REQUIRED rdp_small LABELS "study_file")

add_test(NAME study_file.frequency_sweep COMMAND ${STUDY_TESTS}/frequency_sweep.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/frequency_sweep)
set_tests_properties(study_file.frequency_sweep PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.tangential_form COMMAND ${STUDY_TESTS}/tangential_form.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/tangential_form)
set_tests_properties(study_file.tangential_form PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.roughness_spread COMMAND ${STUDY_TESTS}/roughness_spread.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/roughness_spread)
set_tests_properties(study_file.roughness_spread PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.anisotropic_fcc COMMAND ${STUDY_TESTS}/anisotropic_fcc.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/anisotropic_fcc)
set_tests_properties(study_file.anisotropic_fcc PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.anisotropic_random COMMAND ${STUDY_TESTS}/anisotropic_random.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/anisotropic_random)
set_tests_properties(study_file.anisotropic_random PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.gradation COMMAND ${STUDY_TESTS}/gradation.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/gradation)
set_tests_properties(study_file.gradation PROPERTIES LABELS "study_file;wave" TIMEOUT 1800)

add_test(NAME study_file.paper_fit COMMAND ${STUDY_TESTS}/paper_fit.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/paper_fit)
set_tests_properties(study_file.paper_fit PROPERTIES LABELS "study_file")

# samples.frictionless_end = "reached" on the 500-sphere RDP path (the same cloud as preparation.rdp_small)
add_test(NAME study_file.frictionless_end COMMAND ${STUDY_TESTS}/frictionless_end.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/frictionless_end ${RDP_DIR})
set_tests_properties(study_file.frictionless_end PROPERTIES FIXTURES_REQUIRED rdp_small FIXTURES_SETUP frictionless_reached LABELS "study_file;preparation" TIMEOUT 1200)
# samples.frictionless_end = "at_least" on the same path, against the reached one
add_test(NAME study_file.frictionless_at_least COMMAND ${STUDY_TESTS}/frictionless_at_least.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/frictionless_at_least ${STUDY_WORK}/frictionless_end)
set_tests_properties(study_file.frictionless_at_least PROPERTIES FIXTURES_REQUIRED "rdp_small;frictionless_reached" LABELS "study_file;preparation" TIMEOUT 1200)
# samples.undamped_check_steps = 0 on the same path: the same saved states, no check
add_test(NAME study_file.undamped_check COMMAND ${STUDY_TESTS}/undamped_check.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/undamped_check ${RDP_DIR})
set_tests_properties(study_file.undamped_check PROPERTIES FIXTURES_REQUIRED rdp_small LABELS "study_file;preparation" TIMEOUT 1200)
add_test(NAME study_file.reseat_time COMMAND ${STUDY_TESTS}/reseat_time.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/reseat_time ${RDP_DIR}/rdp_sigma1e5)
set_tests_properties(study_file.reseat_time PROPERTIES FIXTURES_REQUIRED rdp_small LABELS "study_file")
add_test(NAME study_file.packing_sizes COMMAND ${STUDY_TESTS}/packing_sizes.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/packing_sizes)
set_tests_properties(study_file.packing_sizes PROPERTIES LABELS "study_file")
add_test(NAME study_file.shared_start_per_packing COMMAND ${STUDY_TESTS}/shared_start_per_packing.sh ${CMAKE_BINARY_DIR} ${STUDY_WORK}/shared_start_per_packing)
set_tests_properties(study_file.shared_start_per_packing PROPERTIES LABELS "study_file")
