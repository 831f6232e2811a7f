#!/usr/bin/env bash
# Set up, build and run every test (fast and slow tier), then the sweep verbs on a real
# single-node SLURM cluster (tests/slurm/run_cluster_test.sh: root or sudo, about 30 s), then the
# fast tier under ASan + UBSan and the parallel tests under TSan (scripts/test_sanitizers.sh) and
# every reader fuzzed for a bounded time (scripts/fuzz.sh); see docs/fuzzing.md.
# FOOTBENCH_QUICK=1 skips the sanitizer and fuzzing steps (for a quick local check).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
tests/slurm/run_cluster_test.sh build/footbench
if [ "${FOOTBENCH_QUICK:-0}" != 1 ]; then
  scripts/test_sanitizers.sh all
  scripts/fuzz.sh
fi
