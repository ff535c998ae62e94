#!/usr/bin/env bash
# Regenerate docs/validation/stability.md and its maps with one command:
#   scripts/stability_report.sh [MORE sphwave stability OPTIONS...]
# Short runs (0.6 s simulated) of scenarios/stability_dam_break.wave (SPHERIC Test 1's dam
# break on the column) over the knobs that break methods:
#   sweep 1: boundary x CFL factor x sound speed factor, at 30 mm;
#   sweep 2: boundary x viscosity x spacing, at the seed's CFL 0.3 and sound speed 10x.
# About 15 minutes on 2 cores. The sweep resumes: finished runs are kept.
# SPHWAVE=PATH runs that executable (its plugins beside it) instead of building one.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
"$exe" stability scenarios/stability_dam_break.wave \
  --sweep "boundary=repulsive,dynamic cfl=0.1,0.2,0.3,0.5,0.8,1.2 sound_factor=3,5,7,10,20" \
  --sweep "boundary=repulsive,dynamic viscosity=0Pa*s,0.001Pa*s,0.01Pa*s dp=40mm,30mm,20mm" \
  --out "${STABILITY_OUT:-runs/stability}" \
  --report docs/validation/stability.md "$@"
