#!/usr/bin/env bash
# The worked example of docs/sweep-example.md: Sobol indices of the static experiments over the
# plantar fascia, the four ligament groups' stiffness, the heel pad's contact stiffness and the
# muscles' passive shift (experiments/sweeps/sobol_static.toml: Saltelli, 128 base rows, 1152
# tasks of `footbench run all`), run on this machine, then collected. Needs a build
# (scripts/build.sh). Writes results/example_sobol/ and copies the figure and the tables to
# docs/examples/sobol_static.{png,md}. About 10 minutes on 2 cores.
#   WORKERS=4 scripts/example_sobol.sh       tasks at once (default: all cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/example_sobol
build/footbench sweep plan experiments/sweeps/sobol_static.toml --out "$out" --force
# Exit status 3 (some tasks incomplete: a load point that failed) still gives a table; collect
# lists those tasks with their reasons in sweep.md.
build/footbench sweep run "$out" --workers "${WORKERS:-$(nproc)}" > "$out.log" || [ $? -eq 3 ]
grep -A5 '^ran ' "$out.log"
build/footbench sweep collect "$out" || [ $? -eq 3 ]
cp "$out/sweep.png" docs/examples/sobol_static.png
sed 's|!\[sweep\](sweep.png)|![sweep](sobol_static.png)|' "$out/sweep.md" > docs/examples/sobol_static.md
echo "tables in $out/sweep.md (copied to docs/examples/sobol_static.md), figure docs/examples/sobol_static.png"
