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

add_subdirectory(liggghts)

# --- The executable lists the models; the library also works LD_PRELOADed into the stock liggghts.
add_test(NAME liggghts.help_lists_rough_models COMMAND ${LIGGGHTS_ROUGH} -h)
set_tests_properties(liggghts.help_lists_rough_models PROPERTIES LABELS liggghts
  PASS_REGULAR_EXPRESSION "normal: rough, rough/cavarretta; tangential: rough.*model rough tangential rough cohesion off")
liggghts_case(liggghts.ld_preload_into_stock
  "env;LD_PRELOAD=$<TARGET_FILE:liggghts_rough_models>;${LIGGGHTS_STOCK_EXECUTABLE};-in;${DECKS}/tests/contact_normal_sweep.liggghts;-log;run.log;-var;deckdir;${DECKS};-var;material;${PAPER_MATERIAL};-var;delta_max;1e-4;-var;out;forces.txt"
  "${ROUGH_LAW};check-normal;--S_q;1e-6;--file;forces.txt")

# --- Sample preparation: FCC at reduced length (4 x 4 x 40), S_q = 0 and 1 um at 0.1 and 1 MPa.
# The construction comes from the law's inverse and the balance derivation (docs/fcc_prestress.md);
# the check measures LIGGGHTS' actual contact and wall forces after 200 undamped steps: every stress
# within 1e-6 of sigma' (measured: to rounding), kinetic energy ratio < 1e-15, and all 12 contacts for
# every sphere off the walls.
set(FCC_DIR ${WORK}/preparation.fcc)
# (The fixture starts from an empty folder: prepare-fcc.sh keeps states it finds.)
add_test(NAME preparation.fcc.run COMMAND sh -c "rm -rf ${FCC_DIR} && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --out ${FCC_DIR} --S_q '0 1e-6' --sigma '1e5 1e6' --layers-z 40")
set_tests_properties(preparation.fcc.run PROPERTIES FIXTURES_SETUP fcc_states LABELS preparation)
foreach(S_q 0 1e-6)
  foreach(sigma 1e5 1e6)
    set(state ${FCC_DIR}/fcc_Sq${S_q}_sigma${sigma})
    add_test(NAME preparation.fcc.equilibrium_Sq${S_q}_sigma${sigma}
      COMMAND $<TARGET_FILE:packing-state> --state ${state} --sigma ${sigma} --tolerance 1e-6 --max-ke-ratio 1e-15
              --max-unbalanced 1e-6 --summary ${state}.strict.csv)
    add_test(NAME preparation.fcc.interior_has_12_contacts_Sq${S_q}_sigma${sigma}
      COMMAND awk -F, "NR == 2 { print \"fraction of interior spheres with 12 contacts:\", $19; exit !($19 == 1) }" ${state}.summary.csv)
    set_tests_properties(preparation.fcc.equilibrium_Sq${S_q}_sigma${sigma} preparation.fcc.interior_has_12_contacts_Sq${S_q}_sigma${sigma}
      PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)
  endforeach()
endforeach()

# --- Postprocessor input errors: missing, truncated and malformed state files.
set(BAD ${WORK}/bad_input.postproc)
file(MAKE_DIRECTORY ${BAD})
add_test(NAME bad_input.packing_state_missing COMMAND ${EXPECT_ERROR} "packing-state: .*cannot open file" $<TARGET_FILE:packing-state> --state ${BAD}/none)
add_test(NAME bad_input.packing_state_truncated COMMAND ${IN_DIR} ${BAD} sh -c
  "cp ${FCC_DIR}/fcc_Sq0_sigma1e5.walls.txt t.walls.txt && cp ${FCC_DIR}/fcc_Sq0_sigma1e5.contacts.dump t.contacts.dump && head -c 20000 ${FCC_DIR}/fcc_Sq0_sigma1e5.atoms.dump > t.atoms.dump && ${EXPECT_ERROR} 'truncated|fewer than' $<TARGET_FILE:packing-state> --state t")
add_test(NAME bad_input.packing_state_malformed COMMAND ${IN_DIR} ${BAD} sh -c
  "cp ${FCC_DIR}/fcc_Sq0_sigma1e5.walls.txt m.walls.txt && cp ${FCC_DIR}/fcc_Sq0_sigma1e5.atoms.dump m.atoms.dump && sed '12s/^[^ ]*/abc/' ${FCC_DIR}/fcc_Sq0_sigma1e5.contacts.dump > m.contacts.dump && ${EXPECT_ERROR} 'finite numbers' $<TARGET_FILE:packing-state> --state m")
add_test(NAME bad_input.rough_law_table_malformed COMMAND ${IN_DIR} ${BAD} sh -c
  "printf '1e-9 2e-9\\n3e-9 x\\n' > bad.txt && ${EXPECT_ERROR} 'bad.txt:2: .x. is not a finite number' ${ROUGH_LAW} check-normal --S_q 1e-6 --file bad.txt")
add_test(NAME bad_input.rough_law_negative_roughness COMMAND ${EXPECT_ERROR} "--S_q: Value -1e-6 not in range" ${ROUGH_LAW} stages --S_q -1e-6)
add_test(NAME bad_input.fcc_impossible_stress COMMAND ${EXPECT_ERROR} "--sigma: Value -5 not in range" ${ROUGH_LAW} fcc-state --S_q 0 --sigma -5 --layers-z 40)
add_test(NAME bad_input.prepare_fcc_bad_option COMMAND ${EXPECT_ERROR} "--layers-z: Value 1 not in range" ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --layers-z 1)
add_test(NAME bad_input.prepare_random_seed_not_prime COMMAND ${EXPECT_ERROR} "--seed must be a prime above 10000" ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing rdp --seed 10001)
add_test(NAME bad_input.prepare_random_seed_taken COMMAND ${EXPECT_ERROR} "--seed 32452843 is used by the deck" ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing rdp --seed 32452843)
add_test(NAME bad_input.prepare_random_aspect COMMAND ${EXPECT_ERROR} "--aspect must be a number in \\[0.5, 100\\]" ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing rdp --aspect 0)
set_tests_properties(bad_input.prepare_random_seed_not_prime bad_input.prepare_random_seed_taken bad_input.prepare_random_aspect PROPERTIES LABELS bad_input)
set_tests_properties(bad_input.packing_state_truncated bad_input.packing_state_malformed PROPERTIES FIXTURES_REQUIRED fcc_states)
set_tests_properties(bad_input.packing_state_missing bad_input.packing_state_truncated bad_input.packing_state_malformed
  bad_input.rough_law_table_malformed bad_input.rough_law_negative_roughness bad_input.fcc_impossible_stress
  bad_input.prepare_fcc_bad_option PROPERTIES LABELS bad_input)

# --- The same FCC state with 2 MPI ranks (LIGGGHTS' domain decomposition) as in serial.
set(FCC_MPI_DIR ${WORK}/preparation.fcc_mpi)
add_test(NAME preparation.fcc_mpi.run COMMAND sh -c "rm -rf ${FCC_MPI_DIR} && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --out ${FCC_MPI_DIR} --S_q 1e-6 --sigma 1e6 --layers-z 40 --np 2")
set_tests_properties(preparation.fcc_mpi.run PROPERTIES FIXTURES_SETUP fcc_mpi LABELS preparation)
add_test(NAME preparation.fcc_mpi_equals_serial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.sh
  ${FCC_DIR}/fcc_Sq1e-6_sigma1e6.summary.csv ${FCC_MPI_DIR}/fcc_Sq1e-6_sigma1e6.summary.csv 1e-9)
set_tests_properties(preparation.fcc_mpi_equals_serial PROPERTIES FIXTURES_REQUIRED "fcc_states;fcc_mpi" LABELS preparation)
add_test(NAME preparation.fcc_table COMMAND sh -c "${CMAKE_SOURCE_DIR}/scripts/state-table.sh ${FCC_DIR} | grep -c '^| fcc |' | grep -qx 4")
set_tests_properties(preparation.fcc_table PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)

# --- Resume: a preparation folder with one state removed is completed by rerunning the script, and the
# state it makes again equals the first one (kept states are not redone).
set(RESUME_DIR ${WORK}/preparation.fcc_resume)
add_test(NAME preparation.fcc_resume COMMAND sh -c "rm -rf ${RESUME_DIR} && mkdir -p ${RESUME_DIR} && cp ${FCC_DIR}/fcc_Sq0_sigma1e5.* ${FCC_DIR}/fcc_Sq0_sigma1e6.* ${RESUME_DIR}/ && mv ${RESUME_DIR}/fcc_Sq0_sigma1e6.manifest.toml ${RESUME_DIR}/fcc_Sq0_sigma1e6.inputs.toml && rm ${RESUME_DIR}/fcc_Sq0_sigma1e6.summary.csv && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --out ${RESUME_DIR} --S_q 0 --sigma '1e5 1e6' --layers-z 40 > ${RESUME_DIR}/rerun.txt && grep -q 'kept   ${RESUME_DIR}/fcc_Sq0_sigma1e5' ${RESUME_DIR}/rerun.txt && ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.sh ${FCC_DIR}/fcc_Sq0_sigma1e6.summary.csv ${RESUME_DIR}/fcc_Sq0_sigma1e6.summary.csv 0")
set_tests_properties(preparation.fcc_resume PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)

# --- Random packings at the issue's test size (2,000 spheres; about 85 s for RDP, 50 s for RLP on one
# core): cloud -> 1 kPa (RDP frictionless, then mu = 0.15 at 1 kPa) -> 0.1 MPa. The driver fails unless
# every saved state holds without damping and passes packing-state's equilibrium check (stresses within
# 1 %, 3 % at 1 kPa); the check then holds e and C_N to the known ranges and RLP looser than RDP.
foreach(packing rdp rlp)
  add_test(NAME preparation.${packing}_2000.run COMMAND sh -c "rm -rf ${WORK}/preparation.${packing}_2000 && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing ${packing} --n 2000 --sigma 1e5 --out ${WORK}/preparation.${packing}_2000")
  set_tests_properties(preparation.${packing}_2000.run PROPERTIES FIXTURES_SETUP ${packing}_2000 LABELS preparation TIMEOUT 3600)
endforeach()
add_test(NAME preparation.random_2000_ranges_rlp_looser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_random_states.sh ${WORK}/preparation.rdp_2000 ${WORK}/preparation.rlp_2000)
set_tests_properties(preparation.random_2000_ranges_rlp_looser PROPERTIES FIXTURES_REQUIRED "rdp_2000;rlp_2000" LABELS preparation)

# --- Random dense and loose packings of 500 spheres, the states the random wave tests start from (a wave
# through 500 spheres costs a sixth of one through 2,000):
# RDP cloud -> 1 kPa frictionless -> mu = 0.15 at 1 kPa -> 0.1 MPa; RLP cloud -> 1 kPa (mu = 0.15) -> 0.1 MPa.
# The driver itself fails unless every saved state holds without damping and passes packing-state's
# equilibrium check; the tests then check the known ranges and that RLP is looser than RDP.
set(RDP_DIR ${WORK}/preparation.rdp_small)
set(RLP_DIR ${WORK}/preparation.rlp_small)
foreach(packing rdp rlp)
  string(TOUPPER ${packing} PACKING)
  add_test(NAME preparation.${packing}_small.run COMMAND sh -c "rm -rf ${${PACKING}_DIR} && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing ${packing} --n 500 --sigma 1e5 --out ${${PACKING}_DIR}")
  set_tests_properties(preparation.${packing}_small.run PROPERTIES FIXTURES_SETUP ${packing}_small LABELS preparation TIMEOUT 3600)
  foreach(sigma 1e3 1e5)
    add_test(NAME preparation.${packing}_small.ranges_sigma${sigma}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_random_ranges.sh ${${PACKING}_DIR}/${packing}_sigma${sigma}.summary.csv ${packing})
    set_tests_properties(preparation.${packing}_small.ranges_sigma${sigma} PROPERTIES FIXTURES_REQUIRED ${packing}_small LABELS preparation)
  endforeach()
endforeach()
add_test(NAME preparation.rlp_looser_than_rdp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_random_states.sh ${RDP_DIR} ${RLP_DIR})
set_tests_properties(preparation.rlp_looser_than_rdp PROPERTIES FIXTURES_REQUIRED "rdp_small;rlp_small" LABELS preparation)
# A resumed path (0.1 MPa state removed, script rerun) remakes the same state: each stage starts from the
# saved restart file, so interrupted and uninterrupted paths are the same computation.
set(RLP_RESUME ${WORK}/preparation.rlp_resume)
add_test(NAME preparation.rlp_small.resume_identical COMMAND sh -c "rm -rf ${RLP_RESUME} && cp -r ${RLP_DIR} ${RLP_RESUME} && mv ${RLP_RESUME}/rlp_sigma1e5.manifest.toml ${RLP_RESUME}/rlp_sigma1e5.inputs.toml && rm ${RLP_RESUME}/rlp_sigma1e5.summary.csv && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing rlp --n 500 --sigma 1e5 --out ${RLP_RESUME} > ${RLP_RESUME}/rerun.txt && grep -q 'kept ${RLP_RESUME}/rlp_sigma1e3' ${RLP_RESUME}/rerun.txt && ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.sh ${RLP_DIR}/rlp_sigma1e5.summary.csv ${RLP_RESUME}/rlp_sigma1e5.summary.csv 0")
set_tests_properties(preparation.rlp_small.resume_identical PROPERTIES FIXTURES_REQUIRED rlp_small LABELS preparation)
# The RLP path with 2 MPI ranks (LIGGGHTS' domain decomposition). Unlike the lattice, a jamming packing
# is chaotic: another summation order makes another realization, so the 2-rank states must pass the same
# equilibrium checks (the driver) and match the serial ones as realizations do. Held: e within 5 %, C_N
# without rattlers within 5.5 %, about three standard deviations of four serial seeds at 0.1 MPa (e:
# 0.6225-0.6415, s.d. 1.4 %; C_N: 5.136-5.346, s.d. 1.8 %); RDP and RLP differ by 13 % in C_N.
set(RLP_MPI ${WORK}/preparation.rlp_small_mpi)
add_test(NAME preparation.rlp_small_mpi.run COMMAND sh -c "rm -rf ${RLP_MPI} && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-random.sh --packing rlp --n 500 --sigma 1e5 --np 2 --out ${RLP_MPI}")
set_tests_properties(preparation.rlp_small_mpi.run PROPERTIES FIXTURES_SETUP rlp_small_mpi LABELS preparation TIMEOUT 3600 PROCESSORS 2)
foreach(sigma 1e3 1e5)
  add_test(NAME preparation.rlp_small_mpi_like_serial_sigma${sigma} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_realizations.sh
    ${RLP_DIR}/rlp_sigma${sigma}.summary.csv ${RLP_MPI}/rlp_sigma${sigma}.summary.csv 0.05 0.055)
  set_tests_properties(preparation.rlp_small_mpi_like_serial_sigma${sigma} PROPERTIES FIXTURES_REQUIRED "rlp_small;rlp_small_mpi" LABELS preparation)
endforeach()
add_subdirectory(wave)
add_subdirectory(study_file)

# --- Critical time step of the paper-scale FCC sample at 10 MPa from its eigenfrequencies: the paper
# reports 7e-7 s from its eigenmode analysis (one significant digit: held within 6.5e-7 .. 7.5e-7 s).
set(CRIT ${WORK}/stability.fcc_paper)
add_test(NAME stability.fcc_paper_critical_dt COMMAND sh -c "rm -rf ${CRIT} && LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --out ${CRIT} --S_q 0 --sigma 1e7 --layers-z 200 > /dev/null && $<TARGET_FILE:critical-timestep> --state ${CRIT}/fcc_Sq0_sigma1e7 --csv ${CRIT}/dt.csv && awk -F, 'NR == 2 { printf \"critical time step %.4g s (paper: 7e-7 s)\\n\", $6; exit !($6 > 6.5e-7 && $6 < 7.5e-7) }' ${CRIT}/dt.csv")
set_tests_properties(stability.fcc_paper_critical_dt PROPERTIES LABELS stability)
