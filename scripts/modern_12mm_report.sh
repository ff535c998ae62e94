#!/usr/bin/env bash
# Regenerate docs/validation/modern-12mm.md, Test 1 at 12 mm with the seed's scheme (repulsive
# and dynamic walls) beside the modern combination (delta_sph: Wendland C2 at h = 2 dp,
# Fourtakas diffusion, symplectic; mdbc walls of 4 layers with the approach mirror; artificial
# viscosity 0.01), with one command:  scripts/modern_12mm_report.sh
# Each case runs the full 2 s; a run already done is kept (delete its folder and its .done file
# to run it again). The modern combination also runs with the viscosity 0.1 % lower and higher,
# issue 17's ensemble of three (the peak of one run is a sample of a chaotic flow). About 2.5
# hours on 2 cores, the modern runs most of it. MODERN_NO_RUN=1 runs nothing and reports the
# runs that are done.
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
  "delta_sph-mdbc-mirror-nu-0.999|--set scheme=delta_sph --set boundary=mdbc --set wall_layers=4 --set artificial_viscosity=0.01 --set approach_mirror=1 --set viscosity=0.000999Pa*s"
  "delta_sph-mdbc-mirror-nu-1.001|--set scheme=delta_sph --set boundary=mdbc --set wall_layers=4 --set artificial_viscosity=0.01 --set approach_mirror=1 --set viscosity=0.001001Pa*s"
)
for case in "${cases[@]}"; do
  name="${case%%|*}"
  sets="${case#*|}"
  dir="$out/$name"
  if [ ! -f "$dir.done" ] && [ -n "${MODERN_NO_RUN:-}" ]; then
    continue
  fi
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
  text=$("$exe" score "$dir")
  noise=$(echo "$text" | sed -n 's/^noise .*: \([0-9.]*\) N RMS$/\1/p')
  bands=$(echo "$text" | sed -n 's/^bands *//p' | sed 's/ Hz / /g; s/ N//g')
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$sets" "$(cat "$dir.done")" "${noise:-}" \
    "$(echo "$aligned" | tr -d '\n')" "$(echo "$simulated" | tr -d '\n')" "${bands:-}" >> "$rows"
done
checker="${CHECKER:-../shared/checks/test1_force.py}"
{
python3 - "$rows" <<'PY'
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
       "0.5-1.5 s (Welch, detrended), and the same split into bands (`sphwave score`'s `bands` line).",
       "Single runs: one run's peak is a sample of a chaotic flow.", "",
       "| case | run | wall [s] | arrival as simulated [s] | peak | plateau | impulse 1.2 s | impulse 2.0 s | nrmse | noise > 30 Hz [N] | by band [Hz: N] |",
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
noise = {}
for name, sets, wall, status, rms, aligned, simulated, bands in rows:
    a, s = json.loads(aligned), json.loads(simulated)
    noise[name] = float(rms) if rms else None
    out.append(f"| {name} | {status} | {wall} | {num(s['sim']['arrival_s'])} | {pct(a.get('err_peak_N'))} | "
               f"{pct(a.get('err_plateau_N'))} | {pct(a.get('err_impulse_1.2_Ns'))} | {pct(a.get('err_impulse_2.0_Ns'))} | "
               f"{num(a.get('nrmse'), '{:.3f}')} | {num(noise[name], '{:.2f}')} | {bands} |")
out += ["", "Settings of each case (`--set`, besides `dp=12mm`):", ""]
out += [f"- {name}: `{sets}`" for name, sets, *_ in rows]
members = [(json.loads(r[5]), r[0]) for r in rows if r[0].startswith("delta_sph-mdbc-mirror")]
if len(members) > 1:
    out += ["", f"Ensemble of the modern combination ({len(members)} runs, viscosity × (1 − 10⁻³, 1, 1 + 10⁻³) as done), arrivals lined up:", "",
            "| figure | mean | spread (max − min) / mean |", "|---|---:|---:|"]
    for key, label in [("peak_N", "peak [N]"), ("plateau_N", "plateau [N]"), ("impulse_1.2_Ns", "impulse 1.2 s [N s]"),
                       ("impulse_2.0_Ns", "impulse 2.0 s [N s]")]:
        values = [a["sim"][key] for a, _ in members if a["sim"].get(key) is not None]
        if values:
            mean = sum(values) / len(values)
            exp = members[0][0]["exp"][key]
            out.append(f"| {label} | {mean:.3f} ({100 * (mean / exp - 1):+.1f} % of the experiment) | "
                       f"{100 * (max(values) - min(values)) / mean:.1f} % |")
modern = noise.get("delta_sph-mdbc-mirror")
out += ["", "Noise of the modern combination against the seed's scheme (issue 17 asks at most half):", ""]
for seed in ("seed-repulsive", "seed-dynamic"):
    if modern is not None and noise.get(seed):
        out.append(f"- against {seed}: {modern:.2f} / {noise[seed]:.2f} N = {modern / noise[seed]:.2f}")
print("\n".join(out))
PY
# Where each run's nrmse comes from, by the independent checker when it is there.
if [ -f "$checker" ]; then
  echo
  echo "Each run's nrmse split by time window (\`scripts/nrmse_by_window.py\` with the independent checker;"
  echo "the parts' squares add up to the whole's), and the nrmse over 0.45-2.0 s alone:"
  echo
  done_runs=()
  for case in "${cases[@]}"; do
    name="${case%%|*}"
    [ -f "$out/$name.done" ] && done_runs+=("$out/$name")
  done
  python3 scripts/nrmse_by_window.py "$checker" "${done_runs[@]}"
fi
} | python3 scripts/keep_hand_written.py docs/validation/modern-12mm.md scripts/modern_12mm_report.sh
echo "wrote docs/validation/modern-12mm.md"
