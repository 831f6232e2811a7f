#!/usr/bin/env bash
# The paper's gait predictions on this machine (not CI: hours): from the
# quasi-random guess to IPOPT tolerance 1e-4,
#   gait2024/sagittal_4seg at 50 mesh intervals, gait2024/nominal_4seg at 50 and at 100,
# each into results/gait_paper/<mesh>/gait2024/<case>/ with its log; report.json, report.md and
# gait.png are copied to docs/gait-paper/<case>_N<mesh>/. Peak memory from /usr/bin/time when
# present. A killed run keeps its last iterate, with IPOPT's multipliers, barrier parameter and
# scaling, in results/gait_paper/<mesh>/gait2024/<case>.last_iterate (every 10 iterations); rerun
# with RESUME=1 to resume the solve from it (docs/gait.md "Resuming"). An iterate of x alone (the
# older format, without multipliers) is a warm start; RESUME=warm then also starts IPOPT near it (gait predict
# --warm-start: bound pushes of 1e-8, mu_init 1e-4, multipliers from mu), for one that got close
# to the optimum (with IPOPT's defaults it is pushed away from it).
# GUESS=ik starts from the measured cycle (reference_data/gait/IK_Guess_Full_GC.mot, the data-informed
# guess of Falisse et al. 2019, mtj held at 0) instead of the quasi-random guess; its results go to
# results/gait_paper/<mesh>_ik/ and docs/gait-paper/<case>_N<mesh>_ik/. GUESS=FILE.mot takes another.
# COARSE=N solves each run at N mesh intervals first and then at its own mesh from that solution
# (gait predict --coarse-mesh; docs/gait.md "Starting from a coarser mesh"), into
# results/gait_paper/<mesh>_coarse<N>/ and docs/gait-paper/<case>_N<mesh>_coarse<N>/.
#   scripts/gait_paper.sh                 # all three
#   scripts/gait_paper.sh sagittal_4seg:50
#   GUESS=ik scripts/gait_paper.sh nominal_4seg:50
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh >/dev/null
runs=("$@")
[ ${#runs[@]} -gt 0 ] || runs=(sagittal_4seg:50 nominal_4seg:50 nominal_4seg:100)
suffix=
guess_file=
case "${GUESS:-}" in
  "") ;;
  ik) guess_file=reference_data/gait/IK_Guess_Full_GC.mot; suffix=_ik ;;
  *) guess_file=$GUESS; suffix=_$(basename "${GUESS%.*}") ;;
esac
coarse=()
if [ -n "${COARSE:-}" ]; then
  case "$COARSE" in *[!0-9]*|"") echo "gait_paper: COARSE=$COARSE: not a mesh interval count" >&2; exit 2 ;; esac
  suffix=${suffix}_coarse$COARSE
  coarse=(--coarse-mesh "$COARSE")
fi
if [ -n "$guess_file" ] && [ ! -f "$guess_file" ]; then
  echo "gait_paper: GUESS=$GUESS: no file $guess_file" >&2
  exit 2
fi
status=0
for run in "${runs[@]}"; do
  case_name=${run%%:*}
  mesh=${run##*:}
  root=results/gait_paper/$mesh$suffix
  mkdir -p "$root"
  guess=()
  resumed=0
  [ -n "$guess_file" ] && guess=(--guess "$guess_file" --guess-missing default)
  if [ "${RESUME:-0}" != 0 ] && [ -f "$root/gait2024/$case_name.last_iterate" ]; then
    guess=(--guess "$root/gait2024/$case_name.last_iterate")
    resumed=1
    if [ "$RESUME" = warm ] && ! grep -q '^mu = ' "$root/gait2024/$case_name.last_iterate"; then
      guess+=(--warm-start)
    fi
  fi
  log=$root/$case_name.log
  # A resumed run keeps the log of the run it continues: its own goes to the next free .resumeK.log.
  if [ $resumed = 1 ]; then
    k=1
    while [ -e "$root/$case_name.resume$k.log" ]; do k=$((k + 1)); done
    log=$root/$case_name.resume$k.log
  fi
  echo "gait_paper: $case_name, $mesh mesh intervals -> $root/gait2024/$case_name (log $log)"
  timer=()
  [ -x /usr/bin/time ] && timer=(/usr/bin/time -v)
  set +e
  stage=()
  [ $resumed = 0 ] && stage=("${coarse[@]}")
  "${timer[@]}" build/footbench gait predict "gait2024/$case_name" --mesh "$mesh" --tol 1e-4 \
    --out "$root" "${guess[@]}" "${stage[@]}" >"$log" 2>&1
  rc=$?
  set -e
  grep -E "IPOPT:|Maximum resident" "$log" || true
  if [ -f "$root/gait2024/$case_name/report.json" ]; then
    dest=docs/gait-paper/${case_name}_N$mesh$suffix
    mkdir -p "$dest"
    cp "$root/gait2024/$case_name/report.json" "$root/gait2024/$case_name/report.md" \
       "$root/gait2024/$case_name/gait.png" "$dest/"
    grep -E "Maximum resident" "$log" > "$dest/peak_memory.txt" || true
  fi
  [ $rc -eq 0 ] || status=$rc
done
exit $status
