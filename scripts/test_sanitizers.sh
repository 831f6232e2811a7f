#!/usr/bin/env bash
# The tests again under sanitizers (docs/fuzzing.md), each in a build of its own with only what it
# runs (-O1, no debug info, no benchmarks):
#   asan  build-san (clang): AddressSanitizer + UndefinedBehaviorSanitizer (+ libFuzzer coverage,
#         so that scripts/fuzz.sh reuses the objects): footbench, footbench_tests and the fuzz
#         targets; runs the fast tier (every test not named Slow*).
#   tsan  build-tsan (clang): ThreadSanitizer over the tests that run cases in parallel (the
#         runner's threads, `run`/`validate` with --threads, `sweep run`/`resume --workers`): a
#         footbench_tests of only those files (TSAN_TEST_FILES), and the footbench they run.
# Usage: scripts/test_sanitizers.sh [asan|tsan|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
jobs="$(nproc)"
FUZZ_TARGETS=(fuzz_model fuzz_experiment fuzz_reference fuzz_law_table fuzz_osim fuzz_storage fuzz_study)
# The tests that solve cases in parallel, in threads or processes.
TSAN_TEST_FILES="experiments/parallel_runs_test.cpp;fit/tabulated_law_test.cpp;fit/cli_test.cpp;cli/verbs_exit_status_test.cpp;sweep/round_trip_test.cpp"
# Not under ASan: the slow tier (suites or tests named Slow*), and for time the four longest fast
# tests (45-110 s each there), whose code the shorter tests also run: the
# one-second energy integrations of the forward dynamics and the Fig 2 layout renderings.
# GaitPredict: planar gait predictions through the (instrumented) CLI, 1-2 min each uninstrumented;
# the NLP they solve is covered under ASan by tests/predict/gait_problem_test.cpp (evaluations,
# derivatives) and tests/ocp (IPOPT on small problems). GaitStudyRun: a tiny study of such
# predictions end to end (about 30 s uninstrumented); its quantities and measured comparison run
# under ASan in GaitMetrics and MeasuredGait. ValidateGait: `validate --gait`, a static validation
# and two such predictions through the CLI (398 s under ASan, the tier's longest by far); its static
# half runs under ASan in the validate tests. The planar model's full checks of the differenced
# Hessian and of the variables that enter linearly (553 s and 110 s under ASan): the same code
# runs under ASan in their sagittal_4seg samples (GaitOcpHessian.SagittalFourSegmentSample...,
# GaitOcpNonlinearVariables.SagittalFourSegmentSample...).
ASAN_EXCLUDE='(^|[/.])Slow|^ForwardDynamics\..*OverOneSecond$|^Fig2Layout\.|^GaitPredict\.|^GaitStudyRun\.|^ValidateGait\.|^GaitOcpHessian\.PlanarModel|^GaitOcpNonlinearVariables\.PlanarModel'
# Instrumented builds: warnings are the normal build's business (it treats them as errors).
common=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g0" -DFOOTBENCH_WERROR=OFF)

timed() {  # timed LABEL COMMAND...: run, then print how long it took
  local label="$1" start=$SECONDS
  shift
  "$@"
  echo "sanitizers: $label took $((SECONDS - start)) s"
}

if [ "$what" = asan ] || [ "$what" = all ]; then
  cmake -S . -B build-san "${common[@]}" -DFOOTBENCH_SANITIZE=address,undefined -DFOOTBENCH_FUZZ=ON > /dev/null
  timed "asan build" cmake --build build-san -j"$jobs" --target footbench footbench_tests "${FUZZ_TARGETS[@]}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    timed "asan fast tier" ctest --test-dir build-san --output-on-failure -j"$jobs" -E "$ASAN_EXCLUDE"
fi
if [ "$what" = tsan ] || [ "$what" = all ]; then
  cmake -S . -B build-tsan "${common[@]}" -DFOOTBENCH_SANITIZE=thread -DFOOTBENCH_TEST_FILES="$TSAN_TEST_FILES" > /dev/null
  timed "tsan build" cmake --build build-tsan -j"$jobs" --target footbench footbench_tests
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    timed "tsan parallel tests" ctest --test-dir build-tsan --output-on-failure -j"$jobs"
fi
