#!/usr/bin/env bash
# The paper's whole gait study on this machine (not CI: days of CPU at 50 intervals):
# `footbench gait study gait2024` at MESH (default 50) mesh intervals into results/gait_study/,
# then the report, figures and each case's small files copied to docs/gait-paper/study/:
#   report.md, report.json, fig*.png, <case>/{gait.mot, grf.mot, id.sto, report.json}.
# Run again, it resumes: only what is missing, failed or not converged is solved again
# (docs/gait-study.md). Extra arguments go to `gait study` (e.g. --cases nominal_4seg,nerve_block,
# --max-time 7200). The exit status is gait study's (3 when a case did not converge; the copy is
# made all the same, the report says which).
#   scripts/gait_study.sh
#   MESH=100 scripts/gait_study.sh --cases nominal_4seg
set -uo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh > /dev/null || exit 1
MESH=${MESH:-50}
case "$MESH" in *[!0-9]*|"") echo "gait_study: MESH=$MESH: not a mesh interval count" >&2; exit 2 ;; esac
OUT=results/gait_study
DOCS=docs/gait-paper/study
mkdir -p "$OUT"
# The report states how far nominal_4seg at MESH is from its solution at 100 intervals (the paper's
# mesh; docs/gait-paper/nominal_4seg_N100).
REF=()
[ "$MESH" != 100 ] && REF=(--mesh-reference docs/gait-paper/nominal_4seg_N100)
build/footbench gait study gait2024 --mesh "$MESH" --out "$OUT" "${REF[@]}" "$@" 2>&1 | tee -a "$OUT/gait_study.log"
rc=${PIPESTATUS[0]}
[ "$rc" -eq 2 ] && exit 2
mkdir -p "$DOCS"
cp "$OUT/gait2024/report.md" "$OUT/gait2024/report.json" "$DOCS/"
for f in "$OUT"/gait2024/fig*.png; do [ -f "$f" ] && cp "$f" "$DOCS/"; done
for d in "$OUT"/gait2024/*/; do
  name=$(basename "$d")
  [ -f "$d/report.json" ] || continue
  mkdir -p "$DOCS/$name"
  for f in gait.mot grf.mot id.sto report.json; do [ -f "$d/$f" ] && cp "$d/$f" "$DOCS/$name/"; done
done
echo "gait_study: copied to $DOCS (gait study exit status $rc)"
exit "$rc"
