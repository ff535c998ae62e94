#!/usr/bin/env bash
# Regenerate docs/validation/stability.md and its maps with one command:
#   scripts/stability_report.sh [MORE sphwave stability OPTIONS...]
# Short runs (0.6 s simulated) of scenarios/stability_dam_break.wave (SPHERIC Test 1's dam
# break on the column) over the knobs that break methods, for the seed's scheme and for the
# modern combination (scheme = delta_sph: Wendland C2 with h = 2 dp, Fourtakas density
# diffusion, the symplectic integrator; 4 wall layers for its wider kernel):
#   sweep 1: the seed's scheme, boundary x CFL factor x sound speed factor, at 30 mm;
#   sweep 2: the same for delta_sph (repulsive walls included: they blow up at once);
#   sweep 3: delta_sph on dynamic walls, integrator x CFL factor up to 1.6 at sound factor 10:
#            each integrator's CFL ceiling (its symplectic runs are sweep 2's, run once);
#   sweep 4: the seed's scheme, boundary x viscosity x spacing, at CFL 0.3 and sound speed 10x;
#   sweep 5: the same for delta_sph.
# About 30 minutes on 2 cores. The sweep resumes: finished runs are kept.
# SPHWAVE=PATH runs that executable (its plugins beside it) instead of building one.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
modern="scheme=delta_sph wall_layers=4"
cfl="cfl=0.1,0.2,0.3,0.5,0.8,1.2"
"$exe" stability scenarios/stability_dam_break.wave \
  --sweep "boundary=repulsive,dynamic $cfl sound_factor=3,5,7,10,20" \
  --sweep "$modern integrator=symplectic boundary=repulsive,dynamic,mdbc $cfl sound_factor=3,5,7,10,20" \
  --sweep "$modern integrator=predictor_corrector,symplectic boundary=dynamic $cfl,1.6 sound_factor=10" \
  --sweep "boundary=repulsive,dynamic viscosity=0Pa*s,0.001Pa*s,0.01Pa*s dp=40mm,30mm,20mm" \
  --sweep "$modern integrator=symplectic boundary=repulsive,dynamic,mdbc viscosity=0Pa*s,0.001Pa*s,0.01Pa*s dp=40mm,30mm,20mm" \
  --out "${STABILITY_OUT:-runs/stability}" \
  --report docs/validation/stability.md "$@"
