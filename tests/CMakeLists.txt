find_package(GTest REQUIRED)
include(GoogleTest)

# stratosat_test(name lib...): tests/<name>.cc linked with the given libraries
function(stratosat_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}"
                                             STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

stratosat_test(params_test stratosat_core)
stratosat_test(aero_test stratosat_core)
stratosat_test(lagrange_model_test stratosat_analytic)
stratosat_test(mjcf_builder_test stratosat_engine)
stratosat_test(engine_model_test stratosat_engine)

# ---- rendering and plotting (src/render/, tools/plot_fig2.py) --------------------------------
stratosat_test(render_test stratosat_render)
stratosat_test(plot_test)
# a Python with matplotlib (the pyenv python3 on PATH has none)
set(STRATOSAT_PLOT_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with matplotlib for tools/plot_fig2.py")
target_compile_definitions(plot_test PRIVATE STRATOSAT_PLOT_PYTHON="${STRATOSAT_PLOT_PYTHON}")
# ---- end rendering and plotting --------------------------------------------------------------
stratosat_test(engine_vs_analytic_test stratosat_validation)
stratosat_test(force_callbacks_test stratosat_engine)
stratosat_test(commands_test stratosat_app)

# hierarchical controller, one test file per level
stratosat_test(trajectory_test stratosat_control)
stratosat_test(balloon_tracking_test stratosat_control)
stratosat_test(tether_control_test stratosat_control)
stratosat_test(sail_yaw_reference_test stratosat_control)
stratosat_test(yaw_control_test stratosat_control)
stratosat_test(scenario_test stratosat_app)
stratosat_test(scenario_run_test stratosat_app)

# ---- bad input end to end and fuzzing regressions (issue 5) ----------------------------------
# cli_test runs the built program in a subprocess
stratosat_test(cli_test nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE STRATOSAT_CLI="$<TARGET_FILE:stratosat>")
add_dependencies(cli_test stratosat)
# every input under fuzz/regressions/ and fuzz/corpus/ through the fuzzer's own function
stratosat_test(fuzz_regression_test stratosat_app)
target_include_directories(fuzz_regression_test PRIVATE ${STRATOSAT_SOURCE_DIR}/fuzz)
# ---- end issue 5 -----------------------------------------------------------------------------
