#!/usr/bin/env bash
# The README's first quick-start command (run through tools/dev.sh demo):
# plans the kinematic car through data/scenarios/car_forest.json with FMT*PFF
# and the shipped trained networks (models/car), prints cost, planning time
# and tree size, and writes out/demo/plan.svg and out/demo/result.json.
#
# Extra arguments are passed to the planner, e.g. `tools/dev.sh demo --seed=3`.
set -euo pipefail
cd "$(dirname "$0")/.."
out="$PWD/out/demo"
mkdir -p "$out"
bazel run //tools:plan -- \
  --scenario="$PWD/data/scenarios/car_forest.json" \
  --planner=fmt_pff \
  --samples=1000 \
  --seed=1 \
  --out="$out" "$@"
echo "demo: wrote $out/plan.svg and $out/result.json"
