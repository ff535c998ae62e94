#!/usr/bin/env bash
# Regenerate docs/validation/free-when-unused.md: SPHERIC Test 1 at 12 mm (the seed's scheme,
# no shape, motion, wave maker, gauge or friction of issue 18 in it) timed stage by stage by the
# build of OLD_REV (default e160ea1, the last commit before issue 18) beside this tree's build,
# taking turns in both orders, the fastest of ROUNDS (default 6) runs of 100 steps each:
#   scripts/free_when_unused_report.sh [OLD_REV]
# Needs a quiet machine (nothing else running): the ratio is the measurement.
set -euo pipefail
cd "$(dirname "$0")/.."
old_rev="${1:-e160ea1}"
rounds="${ROUNDS:-6}"
old_tree="${OLD_TREE:-/tmp/sphwave-old-$old_rev}"
[ -d "$old_tree" ] || git worktree add -f "$old_tree" "$old_rev"
(cd "$old_tree" && cargo build --release -p sphwave)
cargo build --release -p sphwave
out="$(mktemp -d)"
for round in $(seq 1 "$rounds"); do
  order="old new"; [ $((round % 2)) = 0 ] && order="new old"
  for who in $order; do
    exe="$old_tree/target/release/sphwave"; [ "$who" = new ] && exe=target/release/sphwave
    "$exe" bench scenarios/spheric_test1.wave --set dp=12mm --steps 100 --warmup 10 --threads 2 --json \
      > "$out/$who-$round.json" 2>/dev/null
  done
done
python3 - "$out" "$old_rev" "$(git rev-parse --short HEAD)" "$rounds" <<'PY' > docs/validation/free-when-unused.md
import json, glob, sys
out, old_rev, new_rev, rounds = sys.argv[1:]
def load(who):
    return [json.load(open(f)) for f in sorted(glob.glob(f"{out}/{who}-*.json"))]
old, new = load("old"), load("new")
names = [s["name"] for s in old[0]["stages"]]
assert names == [s["name"] for s in new[0]["stages"]], "the builds time different stages"
print("# Free when unused: Test 1's step, before issue 18 and now\n")
print(f"Written by `scripts/free_when_unused_report.sh {old_rev}`: SPHERIC Test 1 at 12 mm (seed scheme, "
      f"{old[0]['particles']} particles), `sphwave bench --steps 100 --warmup 10 --threads 2`, the build of "
      f"{old_rev} beside {new_rev}, taking turns in both orders; each figure is the fastest of {rounds} runs "
      "(seconds for the 100 steps).\n")
print(f"| stage | {old_rev} [s] | {new_rev} [s] | {new_rev} / {old_rev} | share of the step |")
print("|---|---:|---:|---:|---:|")
wall_old = min(r["wall_s"] for r in old)
for k, name in enumerate(names):
    o = min(r["stages"][k]["seconds"] for r in old)
    n = min(r["stages"][k]["seconds"] for r in new)
    ratio = f"{n / o:.3f}" if o > 1e-3 else "-"
    print(f"| {name} | {o:.4f} | {n:.4f} | {ratio} | {100 * o / wall_old:.1f} % |")
wall_new = min(r["wall_s"] for r in new)
print(f"| whole step (wall) | {wall_old:.3f} | {wall_new:.3f} | {wall_new / wall_old:.3f} | |\n")
print("Each run's whole-step time, in the order run (the machine's own spread):\n")
for who, runs in ((old_rev, old), (new_rev, new)):
    print(f"- {who}: " + ", ".join(f"{r['wall_s']:.3f}" for r in runs))
PY
echo "wrote docs/validation/free-when-unused.md"
