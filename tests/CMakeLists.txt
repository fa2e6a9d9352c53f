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
