#!/usr/bin/env bash
# Regenerate docs/validation/flap-flume.md: the flap wave maker (scenarios/flap_flume_2d.wave)
# beside the piston (scenarios/piston_flume_2d.wave) in the same 2D flume, same target wave
# (H = 4 cm, T = 1.2 s, d = 0.5 m), same spacing, same damping zone, scored by `sphwave waves`:
#   scripts/flap_flume_report.sh [DP (default 10mm)]
# At 10 mm the wave is 4 spacings high, under the 10 a measurement of its height needs, so
# neither height is judged against Biesel here: both paddles lose alike to the resolution, and
# the flap's height over the piston's at one spacing tests the flap's transfer function (and its
# kinematics) against the piston's, which wave-flume.md judges at 4 mm. About 35 min per run on
# one core at 10 mm; the two run side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
dp="${1:-10mm}"
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
out="${FLAP_FLUME_OUT:-runs/flap-flume}"
for paddle in piston flap; do
  dir="$out/$paddle-$dp"
  if [ -f "$dir/checkpoint.bin" ]; then
    "$exe" run --resume "$dir" --threads 1 > "$out/$paddle-$dp.log" 2>&1 &
  elif [ ! -f "$dir/manifest.json" ] || ! grep -q '"completed"' "$dir/manifest.json"; then
    mkdir -p "$out"
    "$exe" run "scenarios/${paddle}_flume_2d.wave" --set "dp=$dp" --threads 1 --checkpoint-every 5min \
      --force --out "$dir" > "$out/$paddle-$dp.log" 2>&1 &
  fi
done
wait
report=docs/validation/flap-flume.md
{
  echo "# The flap wave maker beside the piston"
  echo
  echo "Written by \`scripts/flap_flume_report.sh $dp\` ($(date -u +%Y-%m-%d)). The same 2D flume (d = 0.5 m,"
  echo "6.5 m long, damping over its last 2 m, gauges at 2, 2.5 and 3 m), the same target (H = 4 cm,"
  echo "T = 1.2 s, 2 s ramp), the same spacing ($dp) and scheme; one paddle a piston (Biesel H/S = 1.417,"
  echo "S = 2.82 cm), the other a flap hinged on the bed at its face (H/S = 0.821, S = 4.87 cm at the"
  echo "still-water level, 2.79 deg). Each run scored by \`sphwave waves RUN_DIR\`."
  for paddle in piston flap; do
    echo
    echo "## $paddle"
    echo
    echo '```'
    "$exe" waves "$out/$paddle-$dp" 2>&1 || true
    echo '```'
  done
  echo
  echo "![The flap flume at 10 mm, t = 6 s](flap-flume.frame.png)"
  echo
  echo "The flap flume at t = 6 s (\`python3 scripts/render_2d_frame.py $out/flap-$dp/vtk/particles_00060.vtu"
  echo "docs/validation/flap-flume.frame.png ...\`): pressure; the flap's two faces drawn as its moving particles."
} > "$report"
echo "wrote $report"
