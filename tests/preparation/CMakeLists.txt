# Sample preparation (label preparation) and the bad input of the state tools (label bad_input).
set(PREP ${CMAKE_CURRENT_SOURCE_DIR})
set(FRESH ${CMAKE_CURRENT_SOURCE_DIR}/../run_fresh.sh)
set(COMPARE_SUMMARIES ${CMAKE_CURRENT_SOURCE_DIR}/../compare_summaries.sh)
set(COMPARE_REALIZATIONS ${CMAKE_CURRENT_SOURCE_DIR}/../compare_realizations.sh)
set(SCRIPTS ${CMAKE_SOURCE_DIR}/scripts)

# A driver run into an empty folder as the fixture FIXTURE: run_fresh.sh removes OUT first.
function(preparation_run name fixture out script)
  add_test(NAME ${name} COMMAND ${FRESH} ${CMAKE_BINARY_DIR} ${out} ${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${fixture} LABELS preparation TIMEOUT 3600)
endfunction()

# --- FCC at reduced length (4 x 4 x 40), S_q = 0 and 1 um at 0.1 and 1 MPa. The construction comes from
# the law's inverse and the balance derivation (docs/fcc_prestress.md); the check measures LIGGGHTS'
# actual contact and wall forces after 200 undamped steps: every stress within 1e-6 of sigma' (measured:
# to rounding), kinetic energy ratio < 1e-15, and all 12 contacts for every sphere off the walls.
preparation_run(preparation.fcc.run fcc_states ${FCC_DIR} prepare-fcc.sh --S_q "0 1e-6" --sigma "1e5 1e6" --layers-z 40)
foreach(S_q 0 1e-6)
  foreach(sigma 1e5 1e6)
    set(state ${FCC_DIR}/fcc_Sq${S_q}_sigma${sigma})
    add_test(NAME preparation.fcc.equilibrium_Sq${S_q}_sigma${sigma}
      COMMAND $<TARGET_FILE:packing-state> --state ${state} --sigma ${sigma} --tolerance 1e-6 --max-ke-ratio 1e-15
              --max-unbalanced 1e-6 --summary ${state}.strict.csv)
    add_test(NAME preparation.fcc.interior_has_12_contacts_Sq${S_q}_sigma${sigma}
      COMMAND ${PREP}/interior_has_12_contacts.sh ${state}.summary.csv)
    set_tests_properties(preparation.fcc.equilibrium_Sq${S_q}_sigma${sigma} preparation.fcc.interior_has_12_contacts_Sq${S_q}_sigma${sigma}
      PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)
  endforeach()
endforeach()

# --- Bad input: missing, truncated and malformed state files and tables; bad driver options.
add_test(NAME bad_input.postproc_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../bad_input/postproc_files.sh ${CMAKE_BINARY_DIR}
  ${WORK}/bad_input.postproc ${FCC_DIR}/fcc_Sq0_sigma1e5)
set_tests_properties(bad_input.postproc_files PROPERTIES FIXTURES_REQUIRED fcc_states LABELS bad_input)
add_test(NAME bad_input.rough_law_negative_roughness COMMAND ${EXPECT_ERROR} "--S_q: Value -1e-6 not in range" ${ROUGH_LAW} stages --S_q -1e-6)
add_test(NAME bad_input.fcc_impossible_stress COMMAND ${EXPECT_ERROR} "--sigma: Value -5 not in range" ${ROUGH_LAW} fcc-state --S_q 0 --sigma -5 --layers-z 40)
add_test(NAME bad_input.prepare_fcc_bad_option COMMAND ${EXPECT_ERROR} "--layers-z: Value 1 not in range" ${SCRIPTS}/prepare-fcc.sh --layers-z 1)
# A random path rises from its 1 kPa start: a stage at or below the one before is refused by the planner
# before anything is made (prepare-random.sh --sigma 1e3 used to plan a second 1 kPa stage and then refuse
# it as another path).
add_test(NAME bad_input.random_path_must_rise COMMAND ${EXPECT_ERROR} "stage 1e3 follows 1e3; a random path rises from its 1 kPa start"
  $<TARGET_FILE:study-plan> random-stage --study ${CMAKE_SOURCE_DIR}/studies/paper.toml --packing rdp --S_q 0 --stage 1e3
  --path "1e3_frictionless 1e3 1e3" --out ${WORK}/bad_input.random_path_must_rise/rdp_sigma1e3)
set_tests_properties(bad_input.random_path_must_rise PROPERTIES LABELS bad_input)
add_test(NAME bad_input.prepare_random_seed_not_prime COMMAND ${EXPECT_ERROR} "--seed must be a prime above 10000" ${SCRIPTS}/prepare-random.sh --packing rdp --seed 10001)
add_test(NAME bad_input.prepare_random_seed_taken COMMAND ${EXPECT_ERROR} "--seed 32452843 is used by the deck" ${SCRIPTS}/prepare-random.sh --packing rdp --seed 32452843)
add_test(NAME bad_input.prepare_random_aspect COMMAND ${EXPECT_ERROR} "--aspect must be a number in \\[0.5, 100\\]" ${SCRIPTS}/prepare-random.sh --packing rdp --aspect 0)
set_tests_properties(bad_input.rough_law_negative_roughness bad_input.fcc_impossible_stress bad_input.prepare_fcc_bad_option
  bad_input.prepare_random_seed_not_prime bad_input.prepare_random_seed_taken bad_input.prepare_random_aspect PROPERTIES LABELS bad_input)

# --- The same FCC state with 2 MPI ranks (LIGGGHTS' domain decomposition) as in serial.
preparation_run(preparation.fcc_mpi.run fcc_mpi ${FCC_MPI_DIR} prepare-fcc.sh --S_q 1e-6 --sigma 1e6 --layers-z 40 --np 2)
add_test(NAME preparation.fcc_mpi_equals_serial COMMAND ${COMPARE_SUMMARIES}
  ${FCC_DIR}/fcc_Sq1e-6_sigma1e6.summary.csv ${FCC_MPI_DIR}/fcc_Sq1e-6_sigma1e6.summary.csv 1e-9)
set_tests_properties(preparation.fcc_mpi_equals_serial PROPERTIES FIXTURES_REQUIRED "fcc_states;fcc_mpi" LABELS preparation)
add_test(NAME preparation.fcc_table COMMAND sh -c "${SCRIPTS}/state-table.sh ${FCC_DIR} | grep -c '^| fcc |' | grep -qx 4")
set_tests_properties(preparation.fcc_table PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)

# --- Resume: an interrupted state is made again and equals the first one; finished states are kept.
add_test(NAME preparation.fcc_resume COMMAND ${PREP}/fcc_resume.sh ${CMAKE_BINARY_DIR} ${WORK}/preparation.fcc_resume ${FCC_DIR})
set_tests_properties(preparation.fcc_resume PROPERTIES FIXTURES_REQUIRED fcc_states LABELS preparation)

# --- Random packings at the issue's test size (2,000 spheres; about 85 s for RDP, 50 s for RLP on one
# core): cloud -> 1 kPa (RDP frictionless, then mu = 0.15 at 1 kPa) -> 0.1 MPa. The driver fails unless
# every saved state holds without damping and passes packing-state's equilibrium check (stresses within
# 1 %, 3 % at 1 kPa); the check then holds e and C_N to the known ranges and RLP looser than RDP.
foreach(packing rdp rlp)
  preparation_run(preparation.${packing}_2000.run ${packing}_2000 ${WORK}/preparation.${packing}_2000 prepare-random.sh --packing ${packing} --n 2000 --sigma 1e5)
endforeach()
add_test(NAME preparation.random_2000_ranges_rlp_looser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../check_random_states.sh ${WORK}/preparation.rdp_2000 ${WORK}/preparation.rlp_2000)
set_tests_properties(preparation.random_2000_ranges_rlp_looser PROPERTIES FIXTURES_REQUIRED "rdp_2000;rlp_2000" LABELS preparation)

# --- Random dense and loose packings of 500 spheres, the states the random wave tests start from (a wave
# through 500 spheres costs a sixth of one through 2,000):
# RDP cloud -> 1 kPa frictionless -> mu = 0.15 at 1 kPa -> 0.1 MPa; RLP cloud -> 1 kPa (mu = 0.15) -> 0.1 MPa.
foreach(packing rdp rlp)
  string(TOUPPER ${packing} PACKING)
  preparation_run(preparation.${packing}_small.run ${packing}_small ${${PACKING}_DIR} prepare-random.sh --packing ${packing} --n 500 --sigma 1e5)
  foreach(sigma 1e3 1e5)
    add_test(NAME preparation.${packing}_small.ranges_sigma${sigma}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../check_random_ranges.sh ${${PACKING}_DIR}/${packing}_sigma${sigma}.summary.csv ${packing})
    set_tests_properties(preparation.${packing}_small.ranges_sigma${sigma} PROPERTIES FIXTURES_REQUIRED ${packing}_small LABELS preparation)
  endforeach()
endforeach()
add_test(NAME preparation.rlp_looser_than_rdp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../check_random_states.sh ${RDP_DIR} ${RLP_DIR})
set_tests_properties(preparation.rlp_looser_than_rdp PROPERTIES FIXTURES_REQUIRED "rdp_small;rlp_small" LABELS preparation)
# A resumed path remakes the same state: each stage starts from the saved restart file.
add_test(NAME preparation.rlp_small.resume_identical COMMAND ${PREP}/random_resume.sh ${CMAKE_BINARY_DIR} ${WORK}/preparation.rlp_resume ${RLP_DIR})
set_tests_properties(preparation.rlp_small.resume_identical PROPERTIES FIXTURES_REQUIRED rlp_small LABELS preparation)
# The RLP path with 2 MPI ranks (LIGGGHTS' domain decomposition). Unlike the lattice, a jamming packing
# is chaotic: another summation order makes another realization, so the 2-rank states must pass the same
# equilibrium checks (the driver) and match the serial ones as realizations do. Held: e within 5 %, C_N
# without rattlers within 5.5 %, about three standard deviations of four serial seeds at 0.1 MPa (e:
# 0.6225-0.6415, s.d. 1.4 %; C_N: 5.136-5.346, s.d. 1.8 %); RDP and RLP differ by 13 % in C_N.
set(RLP_MPI ${WORK}/preparation.rlp_small_mpi)
preparation_run(preparation.rlp_small_mpi.run rlp_small_mpi ${RLP_MPI} prepare-random.sh --packing rlp --n 500 --sigma 1e5 --np 2)
set_tests_properties(preparation.rlp_small_mpi.run PROPERTIES PROCESSORS 2)
foreach(sigma 1e3 1e5)
  add_test(NAME preparation.rlp_small_mpi_like_serial_sigma${sigma} COMMAND ${COMPARE_REALIZATIONS}
    ${RLP_DIR}/rlp_sigma${sigma}.summary.csv ${RLP_MPI}/rlp_sigma${sigma}.summary.csv 0.05 0.055)
  set_tests_properties(preparation.rlp_small_mpi_like_serial_sigma${sigma} PROPERTIES FIXTURES_REQUIRED "rlp_small;rlp_small_mpi" LABELS preparation)
endforeach()

# No child outlives its script (LIGGGHTS and the progress watcher after SIGKILL of the driver).
add_test(NAME bad_input.kill_cleanup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../bad_input/kill_cleanup.sh ${CMAKE_BINARY_DIR} ${WORK}/bad_input.kill)
set_tests_properties(bad_input.kill_cleanup PROPERTIES LABELS bad_input)

# --- The preparation deck's guard: a step ten times the planned one stops the stage within its first
# updates with the cause named; the planned step runs the same stage to its end without tripping it.
add_test(NAME preparation.unstable_step_stops COMMAND ${PREP}/unstable_step.sh ${CMAKE_BINARY_DIR} ${WORK}/preparation.unstable_step)
set_tests_properties(preparation.unstable_step_stops PROPERTIES LABELS preparation)
