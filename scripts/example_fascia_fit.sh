#!/usr/bin/env bash
# The worked example of docs/validate-and-fit.md §4: fit the Natali plantar fascia's stiffness
# parameters (mu, k) to the intact Ker et al. (1987) curve with NLopt BOBYQA, then run every
# experiment with the fitted fascia against the nominal model (tables and Fig 2 overlay).
# Needs a build (scripts/build.sh). Writes results/example_fascia_fit/{fit,validate}/.
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/example_fascia_fit
build/footbench fit --param plantar_fascia.mu=14.449e6:0:40e6 --param plantar_fascia.k=254.02e6:0:600e6 \
  --target ker1987/1_intact_natali --experiments ker1987 --max-evals 100 --out "$out/fit"
# fit.md ends with the validate command that reproduces the fitted model; run it.
law=$(grep -o -- '--law [^`]*' "$out/fit/fit.md" | tail -1 | cut -d' ' -f2)
build/footbench validate --law "$law" --name "fitted fascia" --out "$out/validate"
echo "fit in $out/fit/fit.md, comparison in $out/validate/validate.md and fig2_validate.png"
