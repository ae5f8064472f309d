# Wave tests (label wave): LIGGGHTS wave runs against the layer-chain reference, the paper's qualitative
# results, stored V_S of small random packings, and the postprocessors' handling of bad input. Each test
# is a script of this folder.
set(WAVE_WORK ${WORK}/wave)
set(WAVE_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(B ${CMAKE_BINARY_DIR})

# The FCC part of the study at reduced length (80 layers, about 57 D): S_q = 0, 0.5 and 1 um at 0.1, 0.2 and
# 1 MPa, through the study driver itself (preparation, waves, postprocessing, report). Time step 2e-8 s:
# V_S changed by 1e-6 relative between 1e-8 and 2e-8 s on the 40-layer lattice (README, time step).
set(STUDY ${WAVE_WORK}/fcc_study)
set(STUDY_ARGS --packings fcc --S_q "0 5e-7 1e-6" --sigma "1e5 2e5 1e6" --layers-z 80 --dt 2e-8 --vtk-dt 0)
add_test(NAME wave.fcc_study.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../run_fresh.sh ${B} ${STUDY} study.sh ${STUDY_ARGS})
set_tests_properties(wave.fcc_study.run PROPERTIES FIXTURES_SETUP fcc_study LABELS wave TIMEOUT 3600)

# Regression: V_S,P-P and V_S,dL/dt against the layer chain, which includes the lattice's dispersion and
# the wall contacts (docs/wave_analytic.md), held at 0.5 %; P-P and dL/dt within 3 % of each other.
set(checks "")
foreach(S_q 0 1e-6)
  foreach(sigma 1e5 1e6)
    add_test(NAME wave.fcc_vs_chain.Sq${S_q}_sigma${sigma} COMMAND ${WAVE_TESTS}/fcc_vs_chain.sh ${B} ${STUDY}/waves/fcc_Sq${S_q}_sigma${sigma}
      ${WAVE_WORK}/chain_Sq${S_q}_sigma${sigma} --S_q ${S_q} --sigma ${sigma} --layers-z 80)
    set_tests_properties(wave.fcc_vs_chain.Sq${S_q}_sigma${sigma} PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
    list(APPEND checks wave.fcc_vs_chain.Sq${S_q}_sigma${sigma})
  endforeach()
endforeach()

# The paper's conclusions on the lattice, one test each (study-conclusions states each criterion):
# V_S and the cut-off fall with roughness, the falls fade with stress, n rises with roughness and
# approaches the smooth value as sigma' rises, e hardly moves, P-P within 3 % of dL/dt, DEM within 5 % of
# the analytical model, every contact below N_T1 at 0.1 MPa (Fig. 9).
foreach(id vs_falls_with_roughness g0_fall_fades cutoff_falls cutoff_difference_fades n_rises_with_roughness
           n_approaches_smooth e_changes_little pp_within_3_percent fcc_matches_analytic fcc_below_N_T1)
  add_test(NAME wave.fcc_study.${id} COMMAND ${B}/study-conclusions --dir ${STUDY} --out ${WAVE_WORK}/fcc_conclusions_${id}.md --expect ${id})
  set_tests_properties(wave.fcc_study.${id} PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
  list(APPEND checks wave.fcc_study.${id})
endforeach()
# The report carries the table and its figures.
add_test(NAME wave.fcc_study.report COMMAND ${WAVE_TESTS}/report_complete.sh ${STUDY})
set_tests_properties(wave.fcc_study.report PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# Resuming: a second call keeps every finished wave (after the checks that read the first call's files).
# The study's records alone (bench/paper_records.sh) give its tables and conclusions (records_report.sh).
add_test(NAME wave.fcc_study.records COMMAND ${WAVE_TESTS}/records_report.sh ${B} ${STUDY} ${WAVE_WORK}/fcc_records)
set_tests_properties(wave.fcc_study.records PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# each curve of Figs. 6-7 is the rows of the wave its title names (figure_curves.sh)
add_test(NAME wave.fcc_study.figure_curves COMMAND ${WAVE_TESTS}/figure_curves.sh ${B} ${STUDY} ${WAVE_WORK}/figure_curves)
set_tests_properties(wave.fcc_study.figure_curves PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# A wave without an arrival is collected (empty P-P and cut-off) and named as left out of Fig. 7.
add_test(NAME wave.fcc_study.no_arrival COMMAND ${WAVE_TESTS}/no_arrival.sh ${B} ${STUDY} ${WAVE_WORK}/no_arrival)
set_tests_properties(wave.fcc_study.no_arrival PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# A record that ends inside the receiver's window: P-P read, no spectrum, saying why.
add_test(NAME wave.fcc_study.short_record COMMAND ${WAVE_TESTS}/short_record.sh ${B} ${STUDY} ${WAVE_WORK}/short_record)
set_tests_properties(wave.fcc_study.short_record PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave)
# study.sh --jobs 2: two paths at once, the results of one at a time
add_test(NAME wave.study_jobs COMMAND ${WAVE_TESTS}/study_jobs.sh ${B} ${WAVE_WORK}/study_jobs)
set_tests_properties(wave.study_jobs PROPERTIES LABELS wave TIMEOUT 600)
# wave.figures = false: the waves without their own PNGs, V_S and the report's figures unchanged
add_test(NAME wave.study_no_figures COMMAND ${WAVE_TESTS}/study_no_figures.sh ${B} ${WAVE_WORK}/study_no_figures)
set_tests_properties(wave.study_no_figures PROPERTIES LABELS wave TIMEOUT 600)
add_test(NAME wave.fcc_study.resume COMMAND ${WAVE_TESTS}/study_resume.sh ${B} ${STUDY} 9 ${STUDY_ARGS})
set_tests_properties(wave.fcc_study.resume PROPERTIES FIXTURES_REQUIRED fcc_study LABELS wave DEPENDS "wave.fcc_study.report;wave.fcc_study.records;wave.fcc_study.figure_curves;wave.fcc_study.no_arrival;wave.fcc_study.short_record;${checks}")

# P-wave (not in the paper) with the VTK series: 40 layers, against the chain; the .pvd indexes every
# snapshot with its wave time.
set(PWAVE ${WAVE_WORK}/pwave)
add_test(NAME wave.pwave.run COMMAND ${WAVE_TESTS}/run_pwave.sh ${B} ${PWAVE})
set_tests_properties(wave.pwave.run PROPERTIES FIXTURES_SETUP pwave LABELS wave)
add_test(NAME wave.pwave.vs_chain COMMAND ${WAVE_TESTS}/fcc_vs_chain.sh ${B} ${PWAVE}/p ${PWAVE}/chain --S_q 0 --sigma 1e5 --layers-z 40 --direction z)
add_test(NAME wave.pwave.vtk_series COMMAND ${WAVE_TESTS}/check_pvd.sh ${PWAVE}/p)
set_tests_properties(wave.pwave.vs_chain wave.pwave.vtk_series PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)

# Small random packings (the 500-sphere 0.1 MPa states of the preparation tests): V_S against the stored
# references and analytic G0 > DEM G0.
foreach(packing rdp rlp)
  string(TOUPPER ${packing} PACKING)
  add_test(NAME wave.random.${packing}_small COMMAND ${WAVE_TESTS}/random_small.sh ${B} ${${PACKING}_DIR}/${packing}_sigma1e5 ${WAVE_WORK}/${packing}_small/s ${packing})
  set_tests_properties(wave.random.${packing}_small PROPERTIES FIXTURES_REQUIRED ${packing}_small LABELS wave)
endforeach()

# The re-seating on the mesh walls ends when the sample is quiet (and at its cap, with a warning).
add_test(NAME wave.random.reseat_quiet COMMAND ${WAVE_TESTS}/reseat_quiet.sh ${B} ${RDP_DIR}/rdp_sigma1e5 ${WAVE_WORK}/reseat_quiet)
set_tests_properties(wave.random.reseat_quiet PROPERTIES FIXTURES_REQUIRED rdp_small LABELS wave)

# Bad input to the postprocessors and the wave script: a clear message and a non-zero exit.
add_test(NAME bad_input.wave_postproc COMMAND ${WAVE_TESTS}/bad_wave_input.sh ${B} ${WAVE_WORK}/bad_input ${PWAVE}/p)
set_tests_properties(bad_input.wave_postproc PROPERTIES FIXTURES_REQUIRED pwave LABELS "bad_input;wave")

# LIGGGHTS' domain decomposition, the stability guard and the energy balance on the P-wave's state.
add_test(NAME wave.mpi_equals_serial COMMAND ${WAVE_TESTS}/mpi_equals_serial.sh ${B} ${PWAVE}/fcc_Sq0_sigma1e5 ${WAVE_WORK}/mpi)
set_tests_properties(wave.mpi_equals_serial PROPERTIES PROCESSORS 2)
add_test(NAME wave.unstable_step_stops COMMAND ${WAVE_TESTS}/unstable_step.sh ${B} ${PWAVE}/fcc_Sq0_sigma1e5 ${WAVE_WORK}/unstable)
# Energy drift: the balance kinetic + elastic - work of the transmitter follows velocity Verlet's (w dt)^2
# error (check_energy_balance.sh).
add_test(NAME wave.energy_balance_dt2 COMMAND env LIGGGHTS_ROUGH_BUILD=${B} ${WAVE_TESTS}/check_energy_balance.sh ${PWAVE}/fcc_Sq0_sigma1e5 ${WAVE_WORK}/energy)
set_tests_properties(wave.mpi_equals_serial wave.unstable_step_stops wave.energy_balance_dt2 PROPERTIES FIXTURES_REQUIRED pwave LABELS wave)
add_test(NAME bad_input.wave_energy COMMAND ${WAVE_TESTS}/bad_energy_input.sh ${B} ${WAVE_WORK}/bad_energy ${PWAVE}/fcc_Sq0_sigma1e5 ${PWAVE}/p)
set_tests_properties(bad_input.wave_energy PROPERTIES FIXTURES_REQUIRED pwave LABELS bad_input)

# The paper's roughness result on a random dense packing of 2,000 spheres (rdp_roughness.sh).
add_test(NAME wave.rdp_2000_roughness COMMAND ${WAVE_TESTS}/rdp_roughness.sh ${B} ${WAVE_WORK}/rdp_study)
set_tests_properties(wave.rdp_2000_roughness PROPERTIES LABELS wave TIMEOUT 7200)

# Wave records cut short or corrupt, and paths LIGGGHTS cannot take.
add_test(NAME bad_input.wave_records COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../bad_input/wave_records.sh ${B} ${WAVE_WORK}/bad_records ${PWAVE}/p)
set_tests_properties(bad_input.wave_records PROPERTIES FIXTURES_REQUIRED pwave LABELS bad_input)
add_test(NAME bad_input.examples COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../bad_input/examples.sh ${B} ${WAVE_WORK}/bad_examples ${PWAVE}/p)
set_tests_properties(bad_input.examples PROPERTIES FIXTURES_REQUIRED pwave LABELS bad_input)
