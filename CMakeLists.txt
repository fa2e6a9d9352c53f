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

# ---- sanitizers and fuzzing; here, before the targets, so that every target gets them ----------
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

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# the segmented tether's MJCF is written with an XML library (Debian: libtinyxml2-dev)
find_package(tinyxml2 REQUIRED)

# the netCDF C library (Debian: libnetcdf-dev) reads gridded winds (src/env/gridded_wind.cc); found
# with pkg-config, else by its header and library; a missing library stops the configuration here
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
endif()
add_library(stratosat_netcdf INTERFACE)
if(NETCDF_FOUND)
  target_link_libraries(stratosat_netcdf INTERFACE PkgConfig::NETCDF)
else()
  find_path(NETCDF_INCLUDE_DIR netcdf.h)
  find_library(NETCDF_LIBRARY netcdf)
  if(NOT NETCDF_INCLUDE_DIR OR NOT NETCDF_LIBRARY)
    message(FATAL_ERROR "the netCDF C library was not found (neither pkg-config's netcdf nor "
                        "netcdf.h and libnetcdf): install libnetcdf-dev (Debian/Ubuntu: "
                        "apt-get install libnetcdf-dev, or run tools/setup.sh), or set "
                        "NETCDF_INCLUDE_DIR and NETCDF_LIBRARY")
  endif()
  target_include_directories(stratosat_netcdf INTERFACE ${NETCDF_INCLUDE_DIR})
  target_link_libraries(stratosat_netcdf INTERFACE ${NETCDF_LIBRARY})
endif()

# GeographicLib (Debian: libgeographiclib-dev) for the WGS84 geodesy of missions (src/geo/); Debian
# ships no CMake config for it, so its header and library are found directly
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geodesic.hpp)
find_library(GEOGRAPHICLIB_LIBRARY GeographicLib)
if(NOT GEOGRAPHICLIB_INCLUDE_DIR OR NOT GEOGRAPHICLIB_LIBRARY)
  message(FATAL_ERROR "GeographicLib was not found (GeographicLib/Geodesic.hpp and libGeographicLib):"
                      " install libgeographiclib-dev (apt-get install libgeographiclib-dev, or run "
                      "tools/setup.sh), or set GEOGRAPHICLIB_INCLUDE_DIR and GEOGRAPHICLIB_LIBRARY")
endif()
add_library(stratosat_geographiclib INTERFACE)
target_include_directories(stratosat_geographiclib SYSTEM INTERFACE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(stratosat_geographiclib INTERFACE ${GEOGRAPHICLIB_LIBRARY})

# where the committed model and parameter files live (tests and the CLI's defaults find them here)
set(STRATOSAT_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(STRATOSAT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# the libraries, one per folder of src/ (src/CMakeLists.txt), and the stratosat program
add_subdirectory(src)

if(STRATOSAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- benchmarks (benchmarks/*.cc say how they are run; README, "Performance") -------------------
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(render_benchmark benchmarks/render_benchmark.cc)
  target_link_libraries(render_benchmark PRIVATE stratosat_render benchmark::benchmark)
  target_compile_definitions(render_benchmark PRIVATE
                             STRATOSAT_MODELS_DIR="${STRATOSAT_MODELS_DIR}")
  add_executable(world_benchmark benchmarks/world_benchmark.cc)
  target_link_libraries(world_benchmark PRIVATE stratosat_sim benchmark::benchmark)
  target_compile_definitions(world_benchmark PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
  add_executable(step_benchmark benchmarks/step_benchmark.cc)
  target_link_libraries(step_benchmark PRIVATE stratosat_sim benchmark::benchmark)
  target_compile_definitions(step_benchmark PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")
endif()
# instruction counts under callgrind (benchmarks/step_instructions.cc says how)
add_executable(step_instructions benchmarks/step_instructions.cc)
target_link_libraries(step_instructions PRIVATE stratosat_sim)
target_compile_definitions(step_instructions PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")

# members per second, thread scaling and overhead of campaigns (benchmarks/campaign_benchmark.cc)
add_executable(campaign_benchmark benchmarks/campaign_benchmark.cc)
target_link_libraries(campaign_benchmark PRIVATE stratosat_campaign)
target_compile_definitions(campaign_benchmark PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")

# step cost of the segmented tether's two engines against N (benchmarks/chain_benchmark.cc)
add_executable(chain_benchmark benchmarks/chain_benchmark.cc)
target_link_libraries(chain_benchmark PRIVATE stratosat_mujoco stratosat_analytic stratosat_env)
target_compile_definitions(chain_benchmark PRIVATE STRATOSAT_SOURCE_DIR="${STRATOSAT_SOURCE_DIR}")

# frames of a scenario's video without encoding: picture comparisons and renderer profiles
# (benchmarks/render_frames.cc says how)
add_executable(render_frames benchmarks/render_frames.cc)
target_link_libraries(render_frames PRIVATE stratosat_render stratosat_sim)

# ---- fuzzing: fuzz/params_scenario_fuzzer, only with -DSTRATOSAT_FUZZ=ON (fuzz/build.sh) --------
if(STRATOSAT_FUZZ)
  add_subdirectory(fuzz)
endif()
