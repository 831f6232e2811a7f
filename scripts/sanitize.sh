#!/usr/bin/env bash
# The fast tier of the tests under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/.
# Not part of CI (it rebuilds everything instrumented: ~11 minutes on 2 cores, which would take
# the CI run to ~18 of its 20-minute budget); run it after changes to the numerics, memory
# handling or I/O. Last run 2026-12-14 on a clean clone: 353 tests passed (102 s of tests).
# -O1 without debug info keeps the build shorter; pass -g1 as the first argument for line numbers.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
flags="-O1 ${1:--g0}"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DFOOTBENCH_SANITIZE=ON
cmake --build build-asan -j"$(nproc)" --target footbench footbench_tests
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E '^Slow'
