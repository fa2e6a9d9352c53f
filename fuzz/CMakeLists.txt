# The libFuzzer target of the parameter and scenario parsers; added by the top-level CMakeLists.txt
# with -DSTRATOSAT_FUZZ=ON (clang), which also instruments the libraries (see fuzz/build.sh).
# Only the parsers are linked: the scenario reader (with the parameter file and TOML input below it,
# and the controller's preconditions it checks), no engine.
add_executable(params_scenario_fuzzer params_scenario_fuzzer.cc)
target_link_libraries(params_scenario_fuzzer PRIVATE stratosat_scenario)
target_compile_options(params_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(params_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_compile_definitions(params_scenario_fuzzer PRIVATE
                           STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
