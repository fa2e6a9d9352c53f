#!/usr/bin/env bash
# Builds the libFuzzer target in build-fuzz/ (clang++, -fsanitize=fuzzer,address,undefined):
#   bash fuzz/build.sh && build-fuzz/fuzz/params_scenario_fuzzer fuzz/corpus -max_total_time=60
# Needs the Debian packages clang and libclang-rt-14-dev (.ci/run installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${STRATOSAT_FUZZ_BUILD_DIR:-build-fuzz}"
cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSTRATOSAT_FUZZ=ON -DSTRATOSAT_BUILD_TESTS=OFF -DSTRATOSAT_WERROR=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target params_scenario_fuzzer
