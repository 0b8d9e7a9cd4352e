#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer, UndefinedBehaviorSanitizer and
# LeakSanitizer (the `asan` preset; the benchmark smoke is left out: timings under ASan mean
# nothing). Any finding fails the run. CI (.ci/run) runs it after the README's test command;
# the preset builds at -O1 with line tables (-g1) to keep that under ~10 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan
cmake --build --preset asan
ctest --preset asan
