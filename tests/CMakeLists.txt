# Test tiers (labels): unit = the law alone; liggghts = short LIGGGHTS runs against closed forms and
# stock models; bad_input = errors that name the problem. `ctest -L unit` etc. runs one tier.
find_package(GTest REQUIRED)

add_executable(test_rough_law unit/test_rough_law.cpp)
target_link_libraries(test_rough_law PRIVATE rough_law GTest::gtest_main)
target_compile_options(test_rough_law PRIVATE -Wall -Wextra)
add_test(NAME unit.rough_law COMMAND test_rough_law)
set_tests_properties(unit.rough_law PROPERTIES LABELS unit)

set(DECKS ${CMAKE_SOURCE_DIR}/decks)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(IN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/run_in_dir.sh)
set(EXPECT_ERROR ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(LIGGGHTS_ROUGH $<TARGET_FILE:liggghts-rough>)
set(ROUGH_LAW $<TARGET_FILE:rough-law>)

# A LIGGGHTS run (fixture NAME) and the check that reads its output (test NAME).
function(liggghts_case name run_command check_command)
  add_test(NAME ${name}.run COMMAND ${IN_DIR} ${WORK}/${name} ${run_command})
  add_test(NAME ${name} COMMAND ${IN_DIR} ${WORK}/${name} ${check_command})
  set_tests_properties(${name}.run PROPERTIES FIXTURES_SETUP ${name} LABELS liggghts)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${name} LABELS liggghts)
endfunction()

# --- Normal force through LIGGGHTS against the law, at 60 overlaps spanning all three stages.
# delta_max = 1e-4 m reaches the hertzian stage of S_q = 1 um (delta_T2 = 34.6 um for S_q* = 1.41 um).
foreach(partner sphere wall_primitive wall_mesh)
  set(law_partner sphere)
  if(NOT partner STREQUAL sphere)
    set(law_partner wall)
  endif()
  liggghts_case(liggghts.normal_force.${partner}
    "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;partner;${partner};-var;S_q;1e-6;-var;delta_max;1e-4;-var;out;forces.txt"
    "${ROUGH_LAW};check-normal;--S_q;1e-6;--partner;${law_partner};--file;forces.txt")
endforeach()
liggghts_case(liggghts.normal_force.smooth_is_hertz
  "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;S_q;0;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;0;--stages-required;1;--file;forces.txt")
liggghts_case(liggghts.normal_force.cavarretta
  "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;normal;rough/cavarretta;-var;cavarretta_delta_2;2e-6;-var;delta_max;1e-4;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;1e-6;--model;rough/cavarretta;--cavarretta-delta-2;2e-6;--stages-required;2;--file;forces.txt")

# --- Viscous normal damping: off by default (a moving probe still sees the elastic law), and when asked
# for it adds 2 z sqrt(m_eff k_N) v at approach speed v.
liggghts_case(liggghts.normal_force.moving_probe_undamped_by_default
  "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;v_approach;0.01;-var;delta_max;1e-4;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;1e-6;--file;forces.txt")
foreach(partner sphere wall_primitive)
  set(law_partner sphere)
  if(NOT partner STREQUAL sphere)
    set(law_partner wall)
  endif()
  liggghts_case(liggghts.normal_force.damped_${partner}
    "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;partner;${partner};-var;v_approach;0.01;-var;model_settings;normalDampingRatio 0.3;-var;delta_max;1e-4;-var;out;forces.txt"
    "${ROUGH_LAW};check-normal;--S_q;1e-6;--partner;${law_partner};--damping-ratio;0.3;--approach-speed;0.01;--file;forces.txt")
endforeach()

# --- Tangential: k_T/k_N = 2(1-nu)/(2-nu) while sticking, mu N when sliding (asperity stage, S_q = 1 um).
foreach(partner sphere wall_primitive wall_mesh)
  set(law_partner sphere)
  if(NOT partner STREQUAL sphere)
    set(law_partner wall)
  endif()
  liggghts_case(liggghts.tangential.${partner}
    "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_tangential_shear.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;partner;${partner};-var;out;shear.txt"
    "${ROUGH_LAW};check-tangential;--S_q;1e-6;--mu;0.2;--partner;${law_partner};--file;shear.txt")
endforeach()
# Hertzian stage: smooth spheres at 5 um overlap.
liggghts_case(liggghts.tangential.smooth_hertzian
  "${LIGGGHTS_ROUGH};-in;${DECKS}/contact_tangential_shear.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;S_q;0;-var;delta;5e-6;-var;v_shear;0.1;-var;out;shear.txt"
  "${ROUGH_LAW};check-tangential;--S_q;0;--mu;0.2;--file;shear.txt")

add_subdirectory(liggghts)

# --- The executable lists the models; the library also works LD_PRELOADed into the stock liggghts.
add_test(NAME liggghts.help_lists_rough_models COMMAND ${LIGGGHTS_ROUGH} -h)
set_tests_properties(liggghts.help_lists_rough_models PROPERTIES LABELS liggghts
  PASS_REGULAR_EXPRESSION "normal: rough, rough/cavarretta; tangential: rough.*model rough tangential rough cohesion off")
liggghts_case(liggghts.ld_preload_into_stock
  "env;LD_PRELOAD=$<TARGET_FILE:liggghts_rough_models>;${LIGGGHTS_STOCK_EXECUTABLE};-in;${DECKS}/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;delta_max;1e-4;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;1e-6;--file;forces.txt")
