#!/usr/bin/env bash
# Regenerate docs/validation/impact-peak.md: why the modern combination's filtered peak on
# Test 1's column is two to three times the experiment's, with one command:
#   scripts/impact_peak_report.sh
# Test 1 at 16 mm to 0.36 s (past the peak), the modern combination (delta_sph + mdbc 4 layers +
# approach mirror + artificial viscosity 0.01) with one choice changed at a time: the sound
# speed, the integrator, the kernel, the density diffusion, the artificial viscosity; and the
# seed's scheme with the dynamic wall beside them. 8 runs of about 1-3 minutes on 2 cores; a run
# already done is kept (delete its folder and .done file to run it again). Then the filtered
# peak of each run and, with `python3 -m pip install numpy vtk`, the water's profile ahead of
# the column and the pressure on its face from the VTK frames (scripts/impact_front.py), also
# of the 12 mm runs of scripts/modern_12mm_report.sh when they are there.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
out="${IMPACT_OUT:-runs/impact-peak}"
mkdir -p "$out/scenarios"
# The scenario's data folder, which its `experiment` line names relative to the scenario.
[ -e "$out/data" ] || ln -s "$PWD/data" "$out/data"
modern="--set scheme=delta_sph --set boundary=mdbc --set wall_layers=4 --set approach_mirror=1"
# name|a line added to `solver { ... }`|the run's --set options
cases=(
  "modern||$modern --set artificial_viscosity=0.01"
  "modern-sound20||$modern --set artificial_viscosity=0.01 --set sound_factor=20"
  "modern-sound5||$modern --set artificial_viscosity=0.01 --set sound_factor=5"
  "modern-predictor_corrector|integrator = predictor_corrector|$modern --set artificial_viscosity=0.01"
  "modern-cubic_spline|kernel = cubic_spline|$modern --set artificial_viscosity=0.01"
  "modern-no_diffusion|density_diffusion = none|$modern"
  "modern-alpha0.1||$modern --set artificial_viscosity=0.1"
  "seed-dynamic||--set scheme=seed --set boundary=dynamic --set wall_layers=2"
)
for case in "${cases[@]}"; do
  IFS='|' read -r name extra sets <<< "$case"
  [ -f "$out/$name.done" ] && continue
  scenario="$out/scenarios/spheric_test1_$name.wave"
  sed "s|^  scheme = \$scheme.*|  scheme = \$scheme\n  $extra|" scenarios/spheric_test1.wave > "$scenario"
  start=$(date +%s)
  # shellcheck disable=SC2086
  "$exe" run "$scenario" $sets --set dp=16mm --until 0.36s --out "$out/$name" --force > "$out/$name.log" 2>&1 \
    && status=completed || status="stopped (see $name.log)"
  echo "$(( $(date +%s) - start ))	$status	$extra	$sets" > "$out/$name.done"
done
{
  echo "# Test 1's impact peak: which choice of the modern combination carries it"
  echo
  echo "Written by \`scripts/impact_peak_report.sh\`. Test 1 at 16 mm to 0.36 s; the experiment's filtered"
  echo "peak is 33.1 N. Peak: the 13 ms triangular filter's maximum (as \`sphwave score\` filters); raw: the"
  echo "unfiltered force's maximum; arrival: the first time the filtered force passes 5 N, as simulated."
  echo
  echo "| case | run | wall [s] | arrival [s] | peak [N] | peak vs experiment | at [s] | raw max [N] | changed |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---|"
  for case in "${cases[@]}"; do
    name="${case%%|*}"
    IFS=$'\t' read -r wall status extra sets < "$out/$name.done"
    python3 - "$out/$name/probes" "$name" "$status" "$wall" "${extra:-} ${sets}" <<'PY'
import csv, os, sys
probes, name, status, wall, changed = sys.argv[1:]
def column(path, key):
    with open(path) as f:
        return [(float(r["t"]), float(r[key])) for r in csv.DictReader(f)]
try:
    filtered = column(os.path.join(probes, "column_force.filtered.csv"), "fx_filtered")
    raw = column(os.path.join(probes, "column_force.csv"), "fx")
except OSError:
    print(f"| {name} | {status} | {wall} | - | - | - | - | - | `{changed.strip()}` |")
    sys.exit()
arrival = next((t for t, f in filtered if f > 5.0), None)
t_peak, peak = max(filtered, key=lambda r: r[1])
raw_peak = max(f for _, f in raw)
arrival = "never" if arrival is None else f"{arrival:.4f}"
print(f"| {name} | {status} | {wall} | {arrival} | {peak:.1f} | {100 * (peak / 33.1 - 1):+.0f} % | {t_peak:.4f} | "
      f"{raw_peak:.1f} | `{changed.strip()}` |")
PY
  done
  echo
  if python3 -c "import numpy, vtk" 2>/dev/null; then
    echo "## The flow ahead of the column, 16 mm (these runs)"
    echo
    for t in 0.28 0.30 0.32; do
      python3 scripts/impact_front.py "$t" "$out"/modern "$out"/modern-sound20 "$out"/modern-alpha0.1 "$out"/seed-dynamic
      echo
    done
    # The 12 mm runs of scripts/modern_12mm_report.sh, when they are there.
    twelve="${MODERN_OUT:-runs/modern-12mm}"
    if [ -f "$twelve/delta_sph-mdbc-mirror/manifest.json" ]; then
      echo "## The same at 12 mm (the full runs of docs/validation/modern-12mm.md)"
      echo
      for t in 0.30 0.32; do
        python3 scripts/impact_front.py "$t" "$twelve"/delta_sph-mdbc-mirror "$twelve"/seed-repulsive "$twelve"/seed-dynamic
        echo
      done
    fi
  else
    echo "(The front profiles need \`python3 -m pip install numpy vtk\`: not drawn this time.)"
  fi
} | python3 scripts/keep_hand_written.py docs/validation/impact-peak.md scripts/impact_peak_report.sh
echo "wrote docs/validation/impact-peak.md"
