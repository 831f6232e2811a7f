#!/usr/bin/env bash
# Fuzz every reader for a bounded time (docs/fuzzing.md). Uses the instrumented clang build that
# scripts/test_sanitizers.sh makes (build-san: ASan + UBSan + libFuzzer coverage), building the
# fuzz targets there if needed. For each target (tests/fuzz/targets.hpp):
#   1. replay every input a fuzzer ever found (tests/fuzz/regressions/<target>/): must pass;
#   2. fuzz for FUZZ_SECONDS (default 60) from a copy of the seeds (tests/fuzz/<target>/), at most
#      FUZZ_JOBS targets at once (default: the number of cores).
# Any crash, escaped exception, leak, timeout (FUZZ_TIMEOUT s per input, default 10) or sanitizer
# report fails the script; the input is kept in build-san/fuzz/<target>/ and named in the output:
# fix the bug, then add the input to tests/fuzz/regressions/<target>/.
# Usage: scripts/fuzz.sh [target ...]   (default: every target)
set -euo pipefail
cd "$(dirname "$0")/.."
ALL_TARGETS=(model experiment reference law_table osim storage study gait_study iterate trajectory sweep_dir cli)
if [ $# -gt 0 ]; then targets=("$@"); else targets=("${ALL_TARGETS[@]}"); fi
seconds="${FUZZ_SECONDS:-60}"
jobs="${FUZZ_JOBS:-$(nproc)}"
timeout_s="${FUZZ_TIMEOUT:-10}"
build=build-san
[ -f "$build/CMakeCache.txt" ] || { echo "fuzz: no $build; run scripts/test_sanitizers.sh asan first" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in "${targets[@]}"; do
  regressions=(tests/fuzz/regressions/"$t"/*)
  if [ -e "${regressions[0]}" ]; then
    if ! "$build/fuzz_$t" "${regressions[@]}" > "$build/fuzz_$t.replay.log" 2>&1; then
      echo "fuzz: $t: a regression input fails again (see $build/fuzz_$t.replay.log)" >&2
      tail -30 "$build/fuzz_$t.replay.log" >&2
      status=1
    else
      echo "fuzz: $t: ${#regressions[@]} regression inputs pass"
    fi
  fi
done

# One target: fuzz from a fresh copy of its seeds; the summary line goes to stdout.
fuzz_one() {
  local t="$1" build="$2" seconds="$3" timeout_s="$4"
  local dir="$build/fuzz/$t"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/found"
  cp tests/fuzz/"$t"/* "$dir/corpus/"
  local start=$SECONDS rc=0
  "$build/fuzz_$t" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb=2048 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$dir/found/" "$dir/corpus" \
    > "$dir/log" 2>&1 || rc=$?
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
  if [ "$rc" -ne 0 ] || [ -n "$(ls -A "$dir/found")" ]; then
    echo "fuzz: $t: FINDING after $((SECONDS - start)) s (exit $rc): $(ls "$dir/found" | tr '\n' ' ')"
    grep -m1 -B2 -A25 "ERROR\|escaped\|runtime error\|Timeout\|leak" "$dir/log" || tail -40 "$dir/log"
    return 1
  fi
  echo "fuzz: $t: ${execs:-?} executions in $((SECONDS - start)) s, $(ls "$dir/corpus" | wc -l) corpus inputs, no finding"
}
export -f fuzz_one
printf '%s\n' "${targets[@]}" |
  xargs -P "$jobs" -I{} bash -c 'fuzz_one "$@"' _ {} "$build" "$seconds" "$timeout_s" || status=1
exit "$status"
