#!/usr/bin/env bash
# Regenerate docs/validation/modern-12mm.md, Test 1 at 12 mm with the seed's scheme (repulsive
# and dynamic walls) beside the modern combination (delta_sph: Wendland C2 at h = 2 dp,
# Fourtakas diffusion, symplectic; mdbc walls of 4 layers with the approach mirror; artificial
# viscosity 0.01), with one command:  scripts/modern_12mm_report.sh
# Each case runs the full 2 s; a run already done is kept (delete its folder and its .done file
# to run it again). About 75 minutes on 2 cores, the modern run most of it. Single runs: the
# peak of one run is a sample of a chaotic flow, the ensemble of issue 17 is not here.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
out="${MODERN_OUT:-runs/modern-12mm}"
mkdir -p "$out"
rows="$out/scores.tsv"
: > "$rows"
# name|the run's --set options
cases=(
  "seed-repulsive|--set scheme=seed --set boundary=repulsive"
  "seed-dynamic|--set scheme=seed --set boundary=dynamic --set wall_layers=2"
  "delta_sph-mdbc-mirror|--set scheme=delta_sph --set boundary=mdbc --set wall_layers=4 --set artificial_viscosity=0.01 --set approach_mirror=1"
)
for case in "${cases[@]}"; do
  name="${case%%|*}"
  sets="${case#*|}"
  dir="$out/$name"
  if [ ! -f "$dir.done" ]; then
    start=$(date +%s)
    status=completed
    # shellcheck disable=SC2086
    "$exe" run scenarios/spheric_test1.wave $sets --set dp=12mm --out "$dir" --force > "$dir.log" 2>&1 \
      || status="stopped: $(head -1 "$dir/failure.txt" 2>/dev/null || echo "see $dir.log")"
    echo "$(( $(date +%s) - start ))	$status" > "$dir.done"
  fi
  aligned=$("$exe" score "$dir" --json)
  simulated=$("$exe" score "$dir" --shift 0 --json)
  noise=$("$exe" score "$dir" | sed -n 's/^noise .*: \([0-9.]*\) N RMS$/\1/p')
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$sets" "$(cat "$dir.done")" "${noise:-}" \
    "$(echo "$aligned" | tr -d '\n')" "$(echo "$simulated" | tr -d '\n')" >> "$rows"
done
python3 - "$rows" <<'PY' | python3 scripts/keep_hand_written.py docs/validation/modern-12mm.md scripts/modern_12mm_report.sh
import json, sys
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1]) if line.strip()]
def pct(x):
    return "n/a" if x is None else f"{100 * x:+.1f} %"
def num(x, f="{:.4f}"):
    return "n/a" if x is None else f.format(x)
out = ["# Test 1 at 12 mm: the seed's scheme beside the modern combination", "",
       "Written by `scripts/modern_12mm_report.sh`. SPHERIC Test 1 (instant gate, viscosity 0.001 Pa s), 12 mm,",
       "2 s each, scored by `sphwave score` (the independent checker's figures; errors relative to the",
       "experiment, arrivals lined up unless said). Noise: the RMS of the raw column force above 30 Hz,",
       "0.5-1.5 s (Welch, detrended). Single runs: one run's peak is a sample of a chaotic flow.", "",
       "| case | run | wall [s] | arrival as simulated [s] | peak | plateau | impulse 1.2 s | impulse 2.0 s | nrmse | noise > 30 Hz [N] |",
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
noise = {}
for name, sets, wall, status, rms, aligned, simulated in rows:
    a, s = json.loads(aligned), json.loads(simulated)
    noise[name] = float(rms) if rms else None
    out.append(f"| {name} | {status} | {wall} | {num(s['sim']['arrival_s'])} | {pct(a.get('err_peak_N'))} | "
               f"{pct(a.get('err_plateau_N'))} | {pct(a.get('err_impulse_1.2_Ns'))} | {pct(a.get('err_impulse_2.0_Ns'))} | "
               f"{num(a.get('nrmse'), '{:.3f}')} | {num(noise[name], '{:.2f}')} |")
out += ["", "Settings of each case (`--set`, besides `dp=12mm`):", ""]
out += [f"- {name}: `{sets}`" for name, sets, *_ in rows]
modern = noise.get("delta_sph-mdbc-mirror")
out += ["", "Noise of the modern combination against the seed's scheme (issue 17 asks at most half):", ""]
for seed in ("seed-repulsive", "seed-dynamic"):
    if modern is not None and noise.get(seed):
        out.append(f"- against {seed}: {modern:.2f} / {noise[seed]:.2f} N = {modern / noise[seed]:.2f}")
print("\n".join(out))
PY
echo "wrote docs/validation/modern-12mm.md"
