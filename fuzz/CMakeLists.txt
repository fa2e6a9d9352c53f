# The libFuzzer target of the parameter and scenario parsers; added by the top-level CMakeLists.txt
# with -DSTRATOSAT_FUZZ=ON (clang), which also instruments the libraries (see fuzz/build.sh).
# Only the parsers are linked: the core library (params, TOML input) and the scenario reader.
add_executable(params_scenario_fuzzer params_scenario_fuzzer.cc ${STRATOSAT_SOURCE_DIR}/src/io/scenario.cc)
target_link_libraries(params_scenario_fuzzer PRIVATE stratosat_model Eigen3::Eigen)
target_compile_options(params_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(params_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_compile_definitions(params_scenario_fuzzer PRIVATE
                           STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
