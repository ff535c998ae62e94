#!/usr/bin/env bash
# Re-record the independent checker's outputs that tests/force_score_agrees_with_checker.rs
# compares sphwave's scorer with on a clone that has no checker beside it. Run from the
# repository root, with the checker's path if it is not ../shared/checks/test1_force.py.
set -euo pipefail
cd "$(dirname "$0")/.."
checker=${1:-../shared/checks/test1_force.py}
csv=tests/data/test1_30mm_column_force.csv
out=tests/data/checker
mkdir -p "$out"
python3 "$checker" "$csv" --json --shift auto > "$out/test1_30mm_column_force.shift-auto.json"
python3 "$checker" "$csv" --json --shift 0 > "$out/test1_30mm_column_force.shift-0.json"
sha256sum "$checker" | cut -d' ' -f1 > "$out/test1_force.py.sha256"
echo "recorded $out with $checker (sha256 $(cat "$out/test1_force.py.sha256"))"
