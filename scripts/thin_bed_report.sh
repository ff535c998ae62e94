#!/usr/bin/env bash
# Regenerate docs/validation/thin-bed.md, the arrival of Test 1's wave at the column as
# simulated (no shift) by the dynamic-wall family at 16, 12 and 10 mm, with one command:
#   scripts/thin_bed_report.sh
# At 12 and 16 mm Test 1's 10 mm bed is one particle row; the seed's dynamic wall then lets the
# flood over the row knock on the column long before the wave (issue 17). Each case runs to
# 0.45 s (the wave arrives at about 0.3 s as simulated); a run already done is kept (delete its
# folder to run it again). THIN_BED_CASES picks the cases, "boundary:scheme:layers[:alpha[:mirror]]"
# words, alpha the artificial viscosity (default 0), mirror mdbc's approach_mirror (default 0;
# default cases: the seed's dynamic wall, delta_sph with the dynamic wall, with mdbc, with mdbc
# and alpha = 0.01, and with mdbc, alpha = 0.01 and the approach mirror);
# THIN_BED_SPACINGS the spacings (default "16mm 12mm 10mm"). All 12 runs take about 100 minutes
# on 2 cores, the 10 mm ones most of it.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
out="${THIN_BED_OUT:-runs/thin-bed}"
mkdir -p "$out"
rows="$out/arrivals.tsv"
: > "$rows"
for case in ${THIN_BED_CASES:-dynamic:seed:2 dynamic:delta_sph:4 mdbc:delta_sph:4 mdbc:delta_sph:4:0.01 mdbc:delta_sph:4:0.01:1}; do
  IFS=: read -r boundary scheme layers alpha mirror <<< "$case"
  alpha="${alpha:-0}"
  mirror="${mirror:-0}"
  name="$boundary-$scheme-$layers"
  [ "$alpha" = 0 ] || name="$name-a$alpha"
  [ "$mirror" = 0 ] || name="$name-m$mirror"
  for dp in ${THIN_BED_SPACINGS:-16mm 12mm 10mm}; do
    dir="$out/$name-$dp"
    if [ ! -f "$dir.done" ]; then
      start=$(date +%s)
      status=completed
      "$exe" run scenarios/spheric_test1.wave --set boundary="$boundary" --set scheme="$scheme" \
        --set wall_layers="$layers" --set artificial_viscosity="$alpha" --set approach_mirror="$mirror" --set dp="$dp" --until 0.45s --out "$dir" --force > "$dir.log" 2>&1 \
        || status="stopped: $(head -1 "$dir/failure.txt" 2>/dev/null || echo "see $dir.log")"
      echo "$(( $(date +%s) - start ))	$status" > "$dir.done"
    fi
    arrival=$("$exe" score "$dir" --shift 0 --json | python3 -c 'import json,sys; a=json.load(sys.stdin)["sim"]["arrival_s"]; print("" if a is None else a)')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$boundary" "$scheme" "$layers" "$alpha" "$mirror" "$dp" "$arrival" "$(cat "$dir.done")" >> "$rows"
  done
done
python3 - "$rows" <<'PY' | python3 scripts/keep_hand_written.py docs/validation/thin-bed.md scripts/thin_bed_report.sh
import sys, collections
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1]) if line.strip()]
by_case = collections.OrderedDict()
for boundary, scheme, layers, alpha, mirror, dp, arrival, wall, status in rows:
    by_case.setdefault((boundary, scheme, layers, alpha, mirror), {})[dp] = (float(arrival) if arrival else None, wall, status)
out = ["# The thin bed: Test 1's arrival as simulated, 16 / 12 / 10 mm", "",
       "Written by `scripts/thin_bed_report.sh`. SPHERIC Test 1 (instant gate), each case run to 0.45 s; the",
       "arrival is the first time the 13 ms-filtered column force passes 5 N, with no shift (`sphwave score",
       "--shift 0`). At 12 and 16 mm the 10 mm bed is one particle row. Issue 17 asks the dynamic-wall family",
       "to arrive at 12 and 16 mm within 10 ms of its own 10 mm run. The experiment's arrival is 0.3525 s; the",
       "simulations' wave is earlier (an instant gate, no gate friction), so compare runs with each other.", "",
       "| boundary | scheme | layers | α | approach mirror | spacing | arrival [s] | against 10 mm [ms] | wall [s] | run |",
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---|"]
for (boundary, scheme, layers, alpha, mirror), runs in by_case.items():
    ref = runs.get("10mm", (None,))[0]
    for dp, (arrival, wall, status) in runs.items():
        a = "n/a" if arrival is None else f"{arrival:.4f}"
        d = "" if (arrival is None or ref is None or dp == "10mm") else f"{1e3 * (arrival - ref):+.1f}"
        out.append(f"| {boundary} | {scheme} | {layers} | {alpha} | {mirror} | {dp} | {a} | {d} | {wall} | {status} |")
print("\n".join(out))
PY
echo "wrote docs/validation/thin-bed.md"
