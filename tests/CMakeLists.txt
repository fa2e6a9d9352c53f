# tests/ mirrors src/: tests/<folder>/<name>_test.cc tests src/<folder>/<name>.*; shared set-up in
# tests/support/, reference outputs in tests/golden/.
find_package(GTest REQUIRED)
include(GoogleTest)

# stratosat_test(folder/name [ONE_PROCESS] lib...): tests/folder/name.cc linked with the given
# libraries. Each test case is its own ctest test (and process), or with ONE_PROCESS the whole
# binary is one, so that its cases share what it computes once per process (the 10000 s paper runs)
function(stratosat_test path)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "" ${ARGN})
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cc)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}"
                                             STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

stratosat_test(model/params_test stratosat_model)
stratosat_test(model/aero_test stratosat_model)
stratosat_test(analytic/lagrange_model_test stratosat_analytic)
stratosat_test(mujoco/mjcf_builder_test stratosat_mujoco)
stratosat_test(mujoco/engine_model_test stratosat_mujoco)
stratosat_test(mujoco/force_callbacks_test stratosat_mujoco stratosat_analytic)
stratosat_test(mujoco/warning_text_test stratosat_mujoco)
stratosat_test(mujoco/engine_sim_test stratosat_mujoco)
stratosat_test(mujoco/mujoco_messages_test stratosat_mujoco)
stratosat_test(mujoco/mjcf_check_test stratosat_mujoco)
stratosat_test(mujoco/mjcf_references_test stratosat_mujoco)
stratosat_test(validation/engine_vs_analytic_test stratosat_validation)

# hierarchical controller, one test file per level
stratosat_test(control/trajectory_test stratosat_control)
stratosat_test(control/balloon_tracking_test stratosat_control)
stratosat_test(control/tether_control_test stratosat_control)
stratosat_test(control/sail_yaw_reference_test stratosat_control)
stratosat_test(control/yaw_control_test stratosat_control)
stratosat_test(control/hierarchical_controller_test stratosat_control)
stratosat_test(control/controller_error_test stratosat_control)
stratosat_test(control/controller_preconditions_test stratosat_control)

stratosat_test(io/scenario_test stratosat_sim)
stratosat_test(io/toml_input_test stratosat_io)
stratosat_test(io/atomic_file_test stratosat_io)
stratosat_test(io/output_folder_test stratosat_io)
stratosat_test(io/sha256_test stratosat_io)
stratosat_test(io/path_component_test stratosat_sim)
# every input under fuzz/regressions/ and fuzz/corpus/ through the fuzzer's own function
stratosat_test(io/fuzz_regression_test stratosat_sim)
target_include_directories(fuzz_regression_test PRIVATE ${STRATOSAT_SOURCE_DIR}/fuzz)
stratosat_test(sim/scenario_run_test ONE_PROCESS stratosat_sim)
stratosat_test(sim/run_metrics_test stratosat_sim)
stratosat_test(sim/interrupt_test stratosat_sim)
stratosat_test(sim/run_scenario_test stratosat_sim)

stratosat_test(render/render_test stratosat_render)
# tools/plot_fig2.py, with a Python that has matplotlib (the pyenv python3 on PATH has none)
stratosat_test(tools/plot_test)
set(STRATOSAT_PLOT_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with matplotlib for tools/plot_fig2.py")
target_compile_definitions(plot_test PRIVATE STRATOSAT_PLOT_PYTHON="${STRATOSAT_PLOT_PYTHON}")

stratosat_test(cli/commands_test stratosat_cli)
# cli_test runs the built program in a subprocess
stratosat_test(cli/cli_test nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE STRATOSAT_CLI="$<TARGET_FILE:stratosat>")
add_dependencies(cli_test stratosat)
