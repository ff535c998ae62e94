#!/usr/bin/env bash
# Regenerate docs/validation/schemes.md, the seed's scheme beside delta_sph (issue 17), with one
# command:  scripts/scheme_report.sh [MORE sphwave study OPTIONS...]
# SPHERIC Test 1 (instant gate, viscosity 0.001 Pa s) with `scheme = seed` and `scheme =
# delta_sph` (Wendland C2 at h = 2 dp, Fourtakas density diffusion with delta = 0.1, the
# symplectic integrator), each with the repulsive and the dynamic wall (4 layers, so the dynamic
# wall covers Wendland's 4 dp support; the seed's runs take the same 4), at 20 and 16 mm
# (SCHEME_SPACINGS): 8 runs of 2.0 s, about 40 minutes on 2 cores. The study resumes: a
# completed run is kept, so the command can be stopped and run again. Single runs, not
# ensembles: the peak of one run is a sample of a chaotic flow (a 0.1 % change of viscosity moves
# it by 4-19 %).
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
"$exe" study scenarios/spheric_test1.wave \
  --grid scheme=seed,delta_sph --grid boundary=repulsive,dynamic --grid "dp=${SCHEME_SPACINGS:-20mm,16mm}" \
  --set wall_layers=4 \
  --out "${SCHEME_OUT:-runs/test1-schemes}" \
  --report docs/validation/schemes.md "$@"
