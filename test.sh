#!/usr/bin/env bash
# The test command of README.md: installs what is missing, builds, runs the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")"
bash tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
