#!/usr/bin/env bash
# Re-record the reference probe histories tests/probe_regression.rs compares every build with
# (tests/data/regression/): SPHERIC Test 1 at 30 mm to 0.35 s, the wave arriving and its first impact on the column (0.29-0.32 s),
# with the repulsive and the dynamic wall. Run from the repository root after a change that is
# meant to alter results (say why in the commit); `sphwave compare` shows by how much first.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --workspace --quiet
out=tests/data/regression
for boundary in repulsive dynamic; do
  run=target/regression-record/$boundary
  ./target/release/sphwave run scenarios/spheric_test1.wave --set dp=30mm --set boundary=$boundary \
    --until 0.35s --out "$run" --force > /dev/null
  mkdir -p "$out/spheric_test1_30mm_$boundary"
  cp "$run"/probes/*.csv "$out/spheric_test1_30mm_$boundary/"
  echo "recorded $out/spheric_test1_30mm_$boundary from $(git rev-parse --short HEAD)"
done
