# Fuzz test of the readers through the real tools (fuzz_inputs.cpp): seeded corruptions (truncations,
# byte replacements, deleted and duplicated lines, nan/inf/huge numbers, junk lines) of a state, a wave
# run with its snapshots and a study file, 60 per tool; fails on any crash, hang or silent change.
add_executable(fuzz-inputs fuzz_inputs.cpp)
target_link_libraries(fuzz-inputs PRIVATE CLI11::CLI11)
target_compile_options(fuzz-inputs PRIVATE -Wall -Wextra)
add_test(NAME fuzz.inputs COMMAND fuzz-inputs --build ${CMAKE_BINARY_DIR} --work ${WORK}/fuzz --state ${FCC_DIR}/fcc_Sq0_sigma1e5
  --wave ${WORK}/wave/pwave/p --study ${CMAKE_SOURCE_DIR}/studies/main-job.toml --seed 20261216 --per-case 60)
set_tests_properties(fuzz.inputs PROPERTIES FIXTURES_REQUIRED "fcc_states;pwave" LABELS "bad_input;fuzz" TIMEOUT 1200)
