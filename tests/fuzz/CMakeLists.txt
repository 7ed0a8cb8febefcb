# The fuzz target of the scenario input surface (docs/fuzzing.md). The seeded mutation driver
# builds everywhere and runs under CTest; the libFuzzer driver only with clang (LEGSIM_FUZZ).
add_library(legsim_fuzz_target STATIC ScenarioFuzzTarget.cpp ScenarioMutator.cpp)
target_link_libraries(legsim_fuzz_target PUBLIC legsim_lib PRIVATE legsim_warnings)

add_executable(legsim_fuzz_scenarios FuzzScenarios.cpp)
target_link_libraries(legsim_fuzz_scenarios PRIVATE legsim_fuzz_target CLI11::CLI11 legsim_warnings)

# The findings so far, each a small scenario that once crashed, hung or threw something else.
add_test(NAME fuzz_regressions
  COMMAND legsim_fuzz_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
# 2000 seeded mutants of the shipped scenarios (seed 1): the CTest share of the fuzzing.
add_test(NAME fuzz_scenarios_2000 COMMAND legsim_fuzz_scenarios --inputs 2000 --seed 1)
set_tests_properties(fuzz_regressions fuzz_scenarios_2000 PROPERTIES TIMEOUT 300 LABELS fuzz)

if(LEGSIM_FUZZ)
  add_executable(legsim_libfuzzer_scenarios LibFuzzerMain.cpp)
  target_link_libraries(legsim_libfuzzer_scenarios PRIVATE legsim_fuzz_target legsim_warnings)
  target_link_options(legsim_libfuzzer_scenarios PRIVATE -fsanitize=fuzzer)
endif()
