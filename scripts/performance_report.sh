#!/usr/bin/env bash
# Regenerate docs/performance.md and its figures with one command:
#   scripts/performance_report.sh [ARGS FOR sphwave scaling...]
# 1. builds the release binary and plugins;
# 2. runs the spacing sweep into docs/performance/ (scaling.json, scaling.md, scaling.png), and
#    again with the dynamic wall into docs/performance/dynamic/;
# 3. times SPHERIC Test 1 at 12 mm, 100 steps, on 1 and 2 threads, the fastest of 5 runs each
#    (bench_12mm_1t.json, _2t.json);
# 4. writes docs/performance.md from docs/performance.template.md (the performance_page example).
# Arguments go to `sphwave scaling`, e.g. `--spacings 40mm,30mm` (with SWEEP_STEPS=3) for a quick try.
# Timings want an otherwise idle machine; run it under `nice -n 19` beside other work.
# PERF_OUT, PERF_PAGE, SWEEP_STEPS, BENCH_STEPS, BENCH_WARMUP and REPEAT change the data folder,
# the page, the sweep's timed steps per spacing, the 12 mm bench's timed and warm-up steps, and
# the runs per measurement (the fastest kept).
set -euo pipefail
cd "$(dirname "$0")/.."

out="${PERF_OUT:-docs/performance}"
page="${PERF_PAGE:-docs/performance.md}"
steps="${BENCH_STEPS:-100}"
warmup="${BENCH_WARMUP:-20}"
# Timed steps per spacing of the sweep: 30 keep the coarsest (8 ms a step) above a quarter second.
sweep_steps="${SWEEP_STEPS:-30}"
# Runs of each measurement, 1 and 2 threads taking turns; the fastest is kept: on a shared
# virtual machine the slower runs measure the neighbours, not the code.
repeat="${REPEAT:-5}"
exe="${CARGO_TARGET_DIR:-target}/release/sphwave"

echo "== build (release)"
cargo build --release --workspace

echo "== spacing sweep into $out/"
"$exe" scaling scenarios/spheric_test1.wave --out "$out" --steps "$sweep_steps" --repeat "$repeat" "$@"

# The same scene with the dynamic wall (case H's boundary), whose wall particles do work of their
# own (density, pressure): 24 to 5 mm is about 20 k to 1 M particles with its two layers.
echo "== spacing sweep with the dynamic wall into $out/dynamic/"
"$exe" scaling scenarios/spheric_test1.wave --set boundary=dynamic --out "$out/dynamic" \
  --spacings "${DYNAMIC_SPACINGS:-24mm,20mm,16mm,12mm,10mm,8mm,6.5mm,5mm}" \
  --steps "$sweep_steps" --repeat "$repeat" "$@"

# A bench's report goes to FILE (the fastest of the runs given); its stderr (scenario warnings)
# is shown only if it fails.
bench_12mm() {
  local threads="$1" file="$2" log
  log="$(mktemp)"
  echo "== bench at 12 mm, $steps steps after $warmup, $threads thread(s) -> $file"
  if ! "$exe" bench scenarios/spheric_test1.wave --set dp=12mm --steps "$steps" --warmup "$warmup" --threads "$threads" --json \
      >"$file.tmp" 2>"$log"; then
    cat "$log" >&2
    rm -f "$log" "$file.tmp"
    echo "error: the bench at 12 mm on $threads thread(s) failed" >&2
    exit 1
  fi
  rm -f "$log"
  if [ ! -f "$file" ] || faster "$file.tmp" "$file"; then
    mv "$file.tmp" "$file"
  else
    rm -f "$file.tmp"
  fi
}
# Whether bench report $1 stepped faster than $2.
faster() {
  python3 -c 'import json, sys; a, b = (json.load(open(f))["particle_steps_per_s"] for f in sys.argv[1:]); sys.exit(0 if a > b else 1)' "$1" "$2"
}
rm -f "$out/bench_12mm_1t.json" "$out/bench_12mm_2t.json"
for _ in $(seq "$repeat"); do
  bench_12mm 1 "$out/bench_12mm_1t.json"
  bench_12mm 2 "$out/bench_12mm_2t.json"
done

echo "== $page"
cargo run --release --example performance_page -- --template docs/performance.template.md --data "$out" --out "$page"
