# Fuzz test of the readers through the real tools (fuzz_inputs.cpp): seeded corruptions (truncations,
# byte replacements, deleted and duplicated lines, nan/inf/huge numbers, junk lines) of a state, a wave
# run with its snapshots, an energy record, a study file and a finished study's results,
# 120 per tool; fails on any crash, hang or silent change.
add_executable(fuzz-inputs fuzz_inputs.cpp)
target_link_libraries(fuzz-inputs PRIVATE CLI11::CLI11)
target_compile_options(fuzz-inputs PRIVATE -Wall -Wextra)
# The energy record (a few seconds): the P-wave's state again, with --energy-dt.
set(ENERGY ${WORK}/fuzz_energy)
add_test(NAME fuzz.energy_record COMMAND bash -c "rm -rf '${ENERGY}' && LIGGGHTS_ROUGH_BUILD='${CMAKE_BINARY_DIR}' bash '${CMAKE_SOURCE_DIR}/scripts/wave.sh' --state '${WORK}/wave/pwave/fcc_Sq0_sigma1e5' --packing fcc --S_q 0 --sigma 1e5 --vtk-dt 0 --energy-dt 4e-5 --out '${ENERGY}/e'")
set_tests_properties(fuzz.energy_record PROPERTIES FIXTURES_REQUIRED pwave FIXTURES_SETUP fuzz_energy LABELS "bad_input;fuzz")
add_test(NAME fuzz.inputs COMMAND fuzz-inputs --build ${CMAKE_BINARY_DIR} --work ${WORK}/fuzz --state ${FCC_DIR}/fcc_Sq0_sigma1e5
  --wave ${WORK}/wave/pwave/p --study ${CMAKE_SOURCE_DIR}/studies/main-job.toml --energy ${ENERGY}/e
  --finished ${WORK}/wave/fcc_study --seed 20261216 --per-case 120)
set_tests_properties(fuzz.inputs PROPERTIES FIXTURES_REQUIRED "fcc_states;pwave;fuzz_energy;fcc_study" LABELS "bad_input;fuzz" TIMEOUT 1200)
