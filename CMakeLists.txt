cmake_minimum_required(VERSION 3.22)
project(stratosat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STRATOSAT_WERROR "Treat compiler warnings as errors" OFF)
option(STRATOSAT_BUILD_TESTS "Build the GoogleTest suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(STRATOSAT_WERROR)
  add_compile_options(-Werror)
endif()

# ---- sanitizers and fuzzing (issue 5); here, before the targets, so that every target gets them ----
# STRATOSAT_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer, any UB report is fatal (.ci/run)
# STRATOSAT_FUZZ: clang only, adds the libFuzzer target fuzz/params_scenario_fuzzer (fuzz/build.sh);
# every library is then compiled with libFuzzer's coverage instrumentation and the sanitizers
option(STRATOSAT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(STRATOSAT_FUZZ "Build the libFuzzer target of the parameter and scenario parsers (clang)" OFF)
if(STRATOSAT_SANITIZE OR STRATOSAT_FUZZ)
  set(STRATOSAT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                                -fno-sanitize-recover=undefined)
  add_compile_options(${STRATOSAT_SANITIZER_FLAGS})
  add_link_options(${STRATOSAT_SANITIZER_FLAGS})
endif()
if(STRATOSAT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRATOSAT_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), see fuzz/build.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# ---- end sanitizers and fuzzing ----------------------------------------------------------------

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# where the committed model and parameter files live (tests and the CLI's defaults find them here)
set(STRATOSAT_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(STRATOSAT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# core: parameters, frames, aerodynamic force law (no MuJoCo, no Eigen)
add_library(stratosat_core src/params.cc src/toml_input.cc src/aero.cc)
target_include_directories(stratosat_core PUBLIC src)
target_link_libraries(stratosat_core PUBLIC tomlplusplus::tomlplusplus)

# analytic Lagrange reference model (Eigen, independent of MuJoCo)
add_library(stratosat_analytic src/lagrange_model.cc)
target_link_libraries(stratosat_analytic PUBLIC stratosat_core Eigen3::Eigen)

# hierarchical controller (Sec. 3), its design model is the analytic model
add_library(stratosat_control src/trajectory.cc src/balloon_tracking.cc src/tether_control.cc
                              src/sail_yaw_reference.cc src/yaw_control.cc
                              src/hierarchical_controller.cc)
target_link_libraries(stratosat_control PUBLIC stratosat_analytic)

# MuJoCo engine: MJCF generation, coordinate map, force callbacks, simulation
add_library(stratosat_engine src/mjcf_builder.cc src/engine_model.cc src/force_callbacks.cc
                             src/engine_sim.cc)
target_link_libraries(stratosat_engine PUBLIC stratosat_core Eigen3::Eigen mujoco::mujoco)

# engine-vs-analytic validation (shared by `stratosat validate` and the tests)
add_library(stratosat_validation src/validation.cc)
target_link_libraries(stratosat_validation PUBLIC stratosat_engine stratosat_analytic)

# the CLI's subcommands as a library (the executable only parses arguments)
add_library(stratosat_app src/commands.cc src/atomic_file.cc src/scenario.cc src/scenario_run.cc
                          src/run_metrics.cc)
target_link_libraries(stratosat_app PUBLIC stratosat_validation stratosat_control stratosat_render
                                           nlohmann_json::nlohmann_json)

add_executable(stratosat src/cli/main.cc)
target_link_libraries(stratosat PRIVATE stratosat_app CLI11::CLI11)
target_compile_definitions(stratosat PRIVATE STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")

if(STRATOSAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- rendering (src/render/): headless OSMesa frames, MP4 through the ffmpeg program ----------
# (owned by the rendering work; tools/plot_fig2.py is run by tests/plot_test.cc)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(stratosat_render src/render/offscreen_context.cc src/render/frame_renderer.cc
                             src/render/video_encoder.cc src/render/render_run.cc)
target_include_directories(stratosat_render PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(stratosat_render PUBLIC stratosat_engine mujoco::mujoco
                                       PRIVATE ${OSMESA_LIBRARY})

add_executable(stratosat_render_demo src/render/demo_main.cc)
target_link_libraries(stratosat_render_demo PRIVATE stratosat_render CLI11::CLI11)
target_compile_definitions(stratosat_render_demo PRIVATE
                           STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(render_benchmark benchmarks/render_benchmark.cc)
  target_link_libraries(render_benchmark PRIVATE stratosat_render benchmark::benchmark)
  target_compile_definitions(render_benchmark PRIVATE
                             STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")
endif()
# ---- end rendering --------------------------------------------------------------------------

# ---- speed benchmarks (benchmarks/step_benchmark.cc; README, "Performance") -------------------
if(benchmark_FOUND)
  add_executable(step_benchmark benchmarks/step_benchmark.cc)
  target_link_libraries(step_benchmark PRIVATE stratosat_app benchmark::benchmark)
  target_compile_definitions(step_benchmark PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
endif()
# instruction counts under callgrind (benchmarks/step_instructions.cc says how)
add_executable(step_instructions benchmarks/step_instructions.cc)
target_link_libraries(step_instructions PRIVATE stratosat_app)
target_compile_definitions(step_instructions PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")

# ---- fuzzing (issue 5): fuzz/params_scenario_fuzzer, only with -DSTRATOSAT_FUZZ=ON (fuzz/build.sh) ----
if(STRATOSAT_FUZZ)
  add_subdirectory(fuzz)
endif()
# ---- end fuzzing -----------------------------------------------------------------------------
