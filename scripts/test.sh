#!/usr/bin/env bash
# The whole test suite: configure, build (Release), run every test with ctest.
# PLATOON_WERROR=ON (as CI sets it) turns compiler warnings into errors; PLATOON_BUILD_MPI=ON
# (as CI sets it) requires OpenMPI for platoon-mpi, which AUTO builds only where it is found.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -DPLATOON_WERROR="${PLATOON_WERROR:-OFF}" -DPLATOON_BUILD_MPI="${PLATOON_BUILD_MPI:-AUTO}"
cmake --build --preset release
ctest --preset release
