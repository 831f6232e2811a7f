#!/usr/bin/env bash
# Set up, build and run every test (fast and slow tier), then the sweep verbs on a real
# single-node SLURM cluster (tests/slurm/run_cluster_test.sh: root or sudo, about 30 s).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
tests/slurm/run_cluster_test.sh build/footbench
