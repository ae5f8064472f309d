# Wave tests (label wave): LIGGGHTS wave runs against the layer-chain reference, the paper's qualitative
# results, stored V_S of small random packings, and the postprocessors' handling of bad input.
set(WAVE_WORK ${WORK}/wave)
set(ENV_BUILD LIGGGHTS_ROUGH_BUILD=${CMAKE_BINARY_DIR})
set(WAVE_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(LATTICE_CHAIN $<TARGET_FILE:lattice-chain>)
set(WAVE_VELOCITY $<TARGET_FILE:wave-velocity>)

# The FCC part of the study at reduced length (80 layers, about 57 D): S_q = 0 and 1 um at 0.1, 0.2 and
# 1 MPa, through the study driver itself (preparation, waves, postprocessing, report). Time step 2e-8 s:
# V_S changed by 1e-6 relative between 1e-8 and 2e-8 s on the 40-layer lattice (README, time step).
set(STUDY ${WAVE_WORK}/fcc_study)
add_test(NAME wave.fcc_study.run COMMAND sh -c "rm -rf ${STUDY} && ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/study.sh --out ${STUDY} --packings fcc --S_q '0 1e-6' --sigma '1e5 2e5 1e6' --layers-z 80 --dt 2e-8 --vtk-dt 0")
set_tests_properties(wave.fcc_study.run PROPERTIES FIXTURES_SETUP fcc_study LABELS wave TIMEOUT 3600)

# Regression: V_S,P-P and V_S,dL/dt against the layer chain, which includes the lattice's dispersion and
# the wall contacts (docs/wave_analytic.md), held at 0.5 %; P-P and dL/dt within 3 % of each other.
foreach(S_q 0 1e-6)
  foreach(sigma 1e5 1e6)
    set(chain ${WAVE_WORK}/chain_Sq${S_q}_sigma${sigma})
    add_test(NAME wave.fcc_vs_chain.Sq${S_q}_sigma${sigma}
      COMMAND sh -c "${LATTICE_CHAIN} --S_q ${S_q} --sigma ${sigma} --layers-z 80 --dt 2e-8 --out ${chain} && ${WAVE_VELOCITY} --run ${chain} --no-plot && ${WAVE_TESTS}/check_against_chain.sh ${STUDY}/waves/fcc_Sq${S_q}_sigma${sigma} ${chain} 0.005")
    set_tests_properties(wave.fcc_vs_chain.Sq${S_q}_sigma${sigma} PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
  endforeach()
endforeach()

# The paper's qualitative results on the lattice, one test each (check_qualitative.sh says which is which).
set(QUALITATIVE "")
set(names 0 vs_falls_with_roughness relative_fall_larger_at_low_stress n_larger_for_rough cutoff_falls_with_roughness)
foreach(check 1 2 3 4)
  list(GET names ${check} name)
  add_test(NAME wave.fcc_study.${name} COMMAND ${WAVE_TESTS}/check_qualitative.sh ${STUDY} ${check})
  set_tests_properties(wave.fcc_study.${name} PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
  list(APPEND QUALITATIVE wave.fcc_study.${name})
endforeach()
# The report carries the table and its figures.
add_test(NAME wave.fcc_study.report COMMAND sh -c "grep -q '| fcc | 1 | 0.1 |' ${STUDY}/report.md && test -s ${STUDY}/g0.png && test -s ${STUDY}/forces.png && test -s ${STUDY}/waves/fcc_Sq0_sigma1e5.signals.png && test -s ${STUDY}/waves/fcc_Sq0_sigma1e5.spectrum.png && test -s ${STUDY}/waves/fcc_Sq0_sigma1e5.line.png")
set_tests_properties(wave.fcc_study.report PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# Resuming: a second call keeps every finished wave.
add_test(NAME wave.fcc_study.resume COMMAND sh -c "${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/study.sh --out ${STUDY} --packings fcc --S_q '0 1e-6' --sigma '1e5 2e5 1e6' --layers-z 80 --dt 2e-8 --vtk-dt 0 > ${STUDY}/rerun.txt && test $(grep -c 'kept   ${STUDY}/waves' ${STUDY}/rerun.txt) -eq 6")
set_tests_properties(wave.fcc_study.resume PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave DEPENDS "wave.fcc_study.report;${QUALITATIVE};wave.fcc_vs_chain.Sq0_sigma1e5;wave.fcc_vs_chain.Sq0_sigma1e6;wave.fcc_vs_chain.Sq1e-6_sigma1e5;wave.fcc_vs_chain.Sq1e-6_sigma1e6")

# P-wave (not in the paper) with the VTK series: 40 layers, against the chain; the .pvd indexes every
# snapshot with its wave time.
set(PWAVE ${WAVE_WORK}/pwave)
add_test(NAME wave.pwave.run COMMAND sh -c "rm -rf ${PWAVE} && ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/prepare-fcc.sh --out ${PWAVE} --S_q 0 --sigma 1e5 --layers-z 40 > /dev/null && ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/wave.sh --state ${PWAVE}/fcc_Sq0_sigma1e5 --packing fcc --S_q 0 --sigma 1e5 --direction z --dt 2e-8 --vtk-dt 2e-5 --out ${PWAVE}/p")
set_tests_properties(wave.pwave.run PROPERTIES FIXTURES_SETUP pwave LABELS wave)
add_test(NAME wave.pwave.vs_chain COMMAND sh -c "${LATTICE_CHAIN} --S_q 0 --sigma 1e5 --layers-z 40 --direction z --dt 2e-8 --out ${PWAVE}/chain && ${WAVE_VELOCITY} --run ${PWAVE}/chain --no-plot && ${WAVE_TESTS}/check_against_chain.sh ${PWAVE}/p ${PWAVE}/chain 0.005")
set_tests_properties(wave.pwave.vs_chain PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)
add_test(NAME wave.pwave.vtk_series COMMAND ${WAVE_TESTS}/check_pvd.sh ${PWAVE}/p)
set_tests_properties(wave.pwave.vtk_series PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)

# Small random packings (the 500-sphere 0.1 MPa states of the preparation tests): V_S against the stored
# references and analytic G0 > DEM G0.
foreach(packing rdp rlp)
  string(TOUPPER ${packing} PACKING)
  set(run ${WAVE_WORK}/${packing}_small)
  add_test(NAME wave.random.${packing}_small
    COMMAND sh -c "rm -rf ${run} && mkdir -p ${run} && ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/wave.sh --state ${${PACKING}_DIR}/${packing}_sigma1e5 --packing random --S_q 0 --sigma 1e5 --dt 2e-8 --vtk-dt 0 --out ${run}/s && ${ENV_BUILD} ${WAVE_TESTS}/check_random_reference.sh ${CMAKE_SOURCE_DIR}/tests/reference/random_small_vs.csv ${packing} ${run}/s ${${PACKING}_DIR}/${packing}_sigma1e5")
  set_tests_properties(wave.random.${packing}_small PROPERTIES FIXTURES_REQUIRED ${packing}_small LABELS wave)
endforeach()

# Bad input to the postprocessors and the wave script: a clear message and a non-zero exit.
add_test(NAME bad_input.wave_postproc COMMAND ${WAVE_TESTS}/bad_wave_input.sh ${CMAKE_BINARY_DIR} ${WAVE_WORK}/bad_input ${PWAVE}/p)
set_tests_properties(bad_input.wave_postproc PROPERTIES FIXTURES_REQUIRED pwave LABELS "bad_input;wave")

# LIGGGHTS' domain decomposition: an S-wave with 2 MPI ranks gives the serial V_S (0.01 %; measured: equal to
# 7 digits on the 40-layer lattice).
add_test(NAME wave.mpi_equals_serial COMMAND sh -c "rm -f ${PWAVE}/s_np* && for np in 1 2; do ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/wave.sh --state ${PWAVE}/fcc_Sq0_sigma1e5 --packing fcc --S_q 0 --sigma 1e5 --dt 2e-8 --vtk-dt 0 --np $np --out ${PWAVE}/s_np$np > /dev/null || exit 1; done && for m in p-p dl-dt; do a=$(${WAVE_TESTS}/velocity_of.sh ${PWAVE}/s_np1.velocity.csv $m) && b=$(${WAVE_TESTS}/velocity_of.sh ${PWAVE}/s_np2.velocity.csv $m) && awk -v a=$a -v b=$b -v m=$m 'BEGIN { d = a / b - 1; printf \"%s: serial %.6f, 2 ranks %.6f m/s\\n\", m, a, b; exit (d > 1e-4 || d < -1e-4) }' || exit 1; done")
set_tests_properties(wave.mpi_equals_serial PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)

# A time step above the critical one (1.5e-6 s for this state, critical-timestep) is caught by the deck's
# stability guard: the run stops with a message naming the cause, and wave.sh exits with 3.
add_test(NAME wave.unstable_step_stops COMMAND sh -c "${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/wave.sh --state ${PWAVE}/fcc_Sq0_sigma1e5 --packing fcc --S_q 0 --sigma 1e5 --dt 2e-6 --vtk-dt 0 --out ${PWAVE}/unstable > ${PWAVE}/unstable.txt 2>&1; rc=$?; cat ${PWAVE}/unstable.txt; [ $rc -eq 3 ] && grep -q 'unstable integration' ${PWAVE}/unstable.txt && ! test -f ${PWAVE}/unstable.velocity.csv")
set_tests_properties(wave.unstable_step_stops PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)

# Energy drift: the balance kinetic + elastic - work of the transmitter follows velocity Verlet's (w dt)^2
# error (check_energy_balance.sh).
add_test(NAME wave.energy_balance_dt2 COMMAND sh -c "${ENV_BUILD} ${WAVE_TESTS}/check_energy_balance.sh ${PWAVE}/fcc_Sq0_sigma1e5 ${WAVE_WORK}/energy")
set_tests_properties(wave.energy_balance_dt2 PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)
add_test(NAME bad_input.wave_energy COMMAND ${WAVE_TESTS}/bad_energy_input.sh ${CMAKE_BINARY_DIR} ${WAVE_WORK}/bad_energy ${PWAVE}/fcc_Sq0_sigma1e5 ${PWAVE}/p)
set_tests_properties(bad_input.wave_energy PROPERTIES FIXTURES_REQUIRED pwave LABELS bad_input)

# The paper's roughness result on a random dense packing of 2,000 spheres (two RDP paths to 1 MPa and
# four waves through the study driver, about 4 min on one core): V_S falls with S_q, more at 0.1 than at
# 1 MPa (measured: 363.8 -> 280.7 m/s, -22.8 %, at 0.1 MPa; 542.2 -> 502.2 m/s, -7.4 %, at 1 MPa).
set(RDP_STUDY ${WAVE_WORK}/rdp_study)
add_test(NAME wave.rdp_2000_roughness COMMAND sh -c "rm -rf ${RDP_STUDY} && ${ENV_BUILD} ${CMAKE_SOURCE_DIR}/scripts/study.sh --out ${RDP_STUDY} --packings rdp --S_q '0 1e-6' --sigma '1e5 1e6' --n 2000 --vtk-dt 0 && ${WAVE_TESTS}/check_qualitative.sh ${RDP_STUDY} 1 rdp '100000 1000000' && ${WAVE_TESTS}/check_qualitative.sh ${RDP_STUDY} 2 rdp '100000 1000000'")
set_tests_properties(wave.rdp_2000_roughness PROPERTIES LABELS wave TIMEOUT 7200)
