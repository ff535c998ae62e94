#!/usr/bin/env bash
# Regenerate docs/validation/wave-flume.md: the 2D piston flume (scenarios/piston_flume_2d.wave,
# d = 0.5 m) against linear wavemaker theory, scored by `sphwave waves`, with one command:
#   scripts/wave_flume_report.sh [MORE sphwave study OPTIONS...]
# Issue 18's cases: three regular waves of H = 4 cm (H/L = 0.0195, 0.0156, 0.0131 for T = 1.2,
# 1.4, 1.6 s) at 4 mm (H / spacing = 10), in a flume 11 m long whose last 3.1 m (one wavelength of
# the longest wave) is a damping zone, to 10 s; then the reflection at T = 1.2 s with and without
# the zone (damping time 1e9 s: no absorption), to 20 s, at 10 mm. Cost, measured by
# `sphwave check`: 3.4e5 particles and 4.9e10 particle-steps per 4 mm case, about 9 hours on 2
# cores; the two 10 mm cases about 1 hour each. The study resumes from its checkpoints, so the
# command can be stopped and run again (runs/wave-flume).
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
out="${WAVE_FLUME_OUT:-runs/wave-flume}"
flume=(--set length=11m --set zone=3.1m --set boundary=mdbc --set height=4cm)
"$exe" study scenarios/piston_flume_2d.wave "${flume[@]}" \
  --case "T1.2: period=1.2s" --case "T1.4: period=1.4s" --case "T1.6: period=1.6s" \
  --grid dp=4mm --out "$out/theory" "$@"
"$exe" study scenarios/piston_flume_2d.wave "${flume[@]}" --set period=1.2s \
  --case "zone: damping_time=0.2s" --case "no-zone: damping_time=1e9s" \
  --set end=20s --grid dp=10mm --out "$out/reflection" "$@"
report=docs/validation/wave-flume.md
{
  echo "# The 2D piston flume against linear wavemaker theory"
  echo
  echo "Written by \`scripts/wave_flume_report.sh\` ($(date -u +%Y-%m-%d)). Each run scored by"
  echo "\`sphwave waves RUN_DIR\` (docs/scenario-language.md, \"Scoring a wave flume\"): mean wave"
  echo "height per gauge over its clean window against the Biesel target (issue 18: within 5 %),"
  echo "celerity from the phase lag against the dispersion relation (within 2 %), the mean level's"
  echo "change and drift, and the reflection coefficient (Goda and Suzuki; < 10 % with the zone)."
  for dir in "$out"/theory/case=* "$out"/reflection/case=*; do
    [ -d "$dir" ] || continue
    echo
    echo "## $(basename "$dir")"
    echo
    echo '```'
    "$exe" waves "$dir" 2>&1 || true
    echo '```'
  done
} > "$report"
echo "wrote $report"
