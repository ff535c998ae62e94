#!/usr/bin/env bash
# Regenerate docs/validation/speed-accuracy.md, its chart and table, with one command:
#   scripts/speed_accuracy_report.sh [MORE sphwave study OPTIONS...]
# SPHERIC Test 1 (case A's settings: instant gate, viscosity 0.001 Pa s) at 20, 16, 12 and
# 10 mm, with both boundary plugins and sound speed 10x and 20x the expected maximum speed:
# 16 runs of 2.0 s simulated, one after the other on all cores (about 2.5 hours on 2 cores).
# The study resumes: a completed run is kept, so the command can be stopped and run again.
# Runs of the cases studies (runs/test1-study*) with the very same settings are taken over
# instead of run again (`--reuse`); those folders need not exist.
set -euo pipefail
cd "$(dirname "$0")/.."
# SPHWAVE=PATH runs that executable (its plugins beside it) instead of building one.
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
"$exe" study scenarios/spheric_test1.wave \
  --grid sound_factor=10,20 --grid boundary=repulsive,dynamic --grid dp=20mm,16mm,12mm,10mm \
  --out "${SPEED_ACCURACY_OUT:-runs/test1-speed-accuracy}" \
  --reuse runs/test1-study --reuse runs/test1-study-12mm --reuse runs/test1-study-10mm \
  --reference docs/validation/reference/dualsphysics-5.4-test1.csv \
  --report docs/validation/speed-accuracy.md "$@"
