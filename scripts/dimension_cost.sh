#!/usr/bin/env bash
# What a 2D scene saves: scenarios/dam_break_2d.wave against the same dam break extruded to one
# metre of width in 3D (scenarios/dam_break_2d_as_3d.wave), and a symmetric 3D scene run whole
# against its half (scenarios/symmetric_column*.wave). Both pairs take the same time step, so
# the ratio of the time per step is the ratio of the cost of a run.
#   scripts/dimension_cost.sh [SPHWAVE OPTIONS...]     e.g. --threads 2
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
bench() { "$exe" bench "$1" --json --steps "$2" --warmup "$3" "${@:4}"; }
out="${DIMENSION_COST_OUT:-runs/dimension-cost}"
mkdir -p "$out"
bench scenarios/dam_break_2d.wave 3000 200 "$@" > "$out/2d.json"
bench scenarios/dam_break_2d_as_3d.wave 40 5 "$@" > "$out/3d-1m.json"
bench scenarios/symmetric_column.wave 200 20 "$@" > "$out/whole.json"
bench scenarios/symmetric_column_half.wave 200 20 "$@" > "$out/half.json"
python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
r = {k: json.load(open(f"{d}/{k}.json")) for k in ["2d", "3d-1m", "whole", "half"]}
step = lambda b: b["wall_s"] / b["steps"]
print("| scene | particles | ms per step | particle-steps/s | interactions/s |")
print("|---|---:|---:|---:|---:|")
for k, b in r.items():
    print(f"| {b['scenario']} | {b['particles']:,} | {1e3 * step(b):.3f} | {b['particle_steps_per_s']:.3e} | {b['interactions_per_s']:.3e} |")
print(f"\n3D (1 m wide) / 2D cost per step: {step(r['3d-1m']) / step(r['2d']):.0f}x")
print(f"half / whole cost per step: {step(r['half']) / step(r['whole']):.3f} "
      f"(particles {r['half']['particles'] / r['whole']['particles']:.3f})")
PY
