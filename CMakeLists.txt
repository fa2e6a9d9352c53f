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

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# where the committed model and parameter files live (tests and the CLI's defaults find them here)
set(STRATOSAT_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(STRATOSAT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# core: parameters, frames, aerodynamic force law (no MuJoCo, no Eigen)
add_library(stratosat_core src/params.cc src/aero.cc)
target_include_directories(stratosat_core PUBLIC src)
target_link_libraries(stratosat_core PUBLIC tomlplusplus::tomlplusplus)

# analytic Lagrange reference model (Eigen, independent of MuJoCo)
add_library(stratosat_analytic src/lagrange_model.cc)
target_link_libraries(stratosat_analytic PUBLIC stratosat_core Eigen3::Eigen)

# MuJoCo engine: MJCF generation, coordinate map, force callbacks, simulation
add_library(stratosat_engine src/mjcf_builder.cc src/engine_model.cc src/force_callbacks.cc
                             src/engine_sim.cc)
target_link_libraries(stratosat_engine PUBLIC stratosat_core Eigen3::Eigen mujoco::mujoco)

# engine-vs-analytic validation (shared by `stratosat validate` and the tests)
add_library(stratosat_validation src/validation.cc)
target_link_libraries(stratosat_validation PUBLIC stratosat_engine stratosat_analytic)

# the CLI's subcommands as a library (the executable only parses arguments)
add_library(stratosat_app src/commands.cc src/atomic_file.cc)
target_link_libraries(stratosat_app PUBLIC stratosat_validation nlohmann_json::nlohmann_json)

add_executable(stratosat src/cli/main.cc)
target_link_libraries(stratosat PRIVATE stratosat_app CLI11::CLI11)
target_compile_definitions(stratosat PRIVATE STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")

if(STRATOSAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
