#!/usr/bin/env bash
# The whole test suite: configure, build (Release), run every test with ctest.
# PLATOON_WERROR=ON (as CI sets it) turns compiler warnings into errors.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -DPLATOON_WERROR="${PLATOON_WERROR:-OFF}"
cmake --build --preset release
ctest --preset release
