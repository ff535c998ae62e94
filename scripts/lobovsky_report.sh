#!/usr/bin/env bash
# Regenerate docs/validation/lobovsky.md, the wall pressures of Lobovsky et al. (2014), with one
# command:  scripts/lobovsky_report.sh
# scenarios/lobovsky_2014.wave with the seed's scheme and with delta_sph (dynamic wall, 4 layers
# for delta_sph's h = 2 dp; the seed's runs its 2) at LOBOVSKY_SPACINGS (default 20 and 15 mm):
# 4 runs of 0.8 s, about 15 minutes on 2 cores. The experiment's data: ../shared/data or data/.
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${SPHWAVE:-${CARGO_TARGET_DIR:-target}/release/sphwave}"
[ -n "${SPHWAVE:-}" ] || cargo build --release --workspace
data=data/lobovsky-2014
[ -d "$data" ] || data=../shared/data/lobovsky-2014
out="${LOBOVSKY_OUT:-runs/lobovsky}"
mkdir -p "$out"
runs=()
for dp in ${LOBOVSKY_SPACINGS:-20mm 15mm}; do
  for scheme in seed delta_sph; do
    layers=2; [ "$scheme" = delta_sph ] && layers=4
    dir="$out/$scheme-$dp"
    "$exe" run scenarios/lobovsky_2014.wave --set dp="$dp" --set scheme="$scheme" --set wall_layers="$layers" \
      --out "$dir" --force > "$dir.log" 2>&1 || echo "run $dir failed (see $dir.log)"
    runs+=("$dir")
  done
done
cargo run --release --example lobovsky_report -- --data "$data" --out docs/validation/lobovsky.md "${runs[@]}"
