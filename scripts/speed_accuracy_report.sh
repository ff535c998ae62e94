#!/usr/bin/env bash
# Regenerate docs/validation/speed-accuracy.md (cost against accuracy) and
# docs/validation/convergence.md (Richardson extrapolation and GCI), with one command:
#   scripts/speed_accuracy_report.sh [MORE sphwave study OPTIONS...]
# SPHERIC Test 1 (case A's settings: instant gate, viscosity 0.001 Pa s), 2.0 s each, at 20, 16,
# 12 and 10 mm: the seed's scheme with both of its walls, and the modern combination (delta_sph:
# Wendland C2, Fourtakas diffusion, symplectic; mdbc walls of 4 layers with the approach mirror;
# artificial viscosity 0.01), all at sound speed 10x the expected maximum speed; then the same
# three at 20 / 14 / 10 mm for the convergence study (its 20 and 10 mm runs taken over from the
# first study). 15 runs, one after the other on all cores: about 5 hours on 2 cores, the modern
# runs most of it. (The seed's runs at sound factor 20 were in this chart until 2026-12-20; their
# figures are in git 3257736, and the sound speed's effect on the modern peak in
# docs/validation/impact-peak.md.)
# The studies resume: a completed run is kept, so the command can be stopped and run again.
# Runs of the cases studies (runs/test1-study*) and of scripts/modern_12mm_report.sh with the
# very same settings are taken over instead of run again (`--reuse`); those folders need not
# exist.
set -euo pipefail
cd "$(dirname "$0")/.."
# SPHWAVE=PATH runs that executable (its plugins beside it) instead of building one.
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
speed="${SPEED_ACCURACY_OUT:-runs/test1-speed-accuracy}"
modern="scheme=delta_sph boundary=mdbc wall_layers=4 artificial_viscosity=0.01 approach_mirror=1"
seed_and_modern=(
  --case "seed-repulsive: boundary=repulsive sound_factor=10"
  --case "seed-dynamic: boundary=dynamic sound_factor=10"
  --case "modern: $modern sound_factor=10"
)
"$exe" study scenarios/spheric_test1.wave "${seed_and_modern[@]}" \
  --grid dp=20mm,16mm,12mm,10mm --out "$speed" \
  --reuse runs/test1-study --reuse runs/test1-study-12mm --reuse runs/test1-study-10mm \
  --reuse "${MODERN_OUT:-runs/modern-12mm}" \
  --reference docs/validation/reference/dualsphysics-5.4-test1.csv \
  --report docs/validation/speed-accuracy.md "$@"
"$exe" study scenarios/spheric_test1.wave "${seed_and_modern[@]}" \
  --grid dp=20mm,14mm,10mm --out "${CONVERGENCE_OUT:-runs/test1-convergence}" --reuse "$speed" \
  --report docs/validation/convergence.md "$@"
