#!/usr/bin/env bash
# Regenerates the stored plans from the worktree root, after
# `bazel build //tools:plan`: the 1000-sample, seed-1 FMT*PFF plan (fmt_pff_paper,
# the planner these files were made with, then named fmt_pff) of each
# shipped scenario, its result.json reduced to the solution and its cost.
set -euo pipefail
for name in di_walls di_forest car_forest car_walls; do
  bazel-bin/tools/plan --scenario="data/scenarios/${name}.json" --planner=fmt_pff_paper \
      --samples=1000 --seed=1 --out="/tmp/plan_${name}" >/dev/null
  python3 - "$name" <<'PY'
import json, sys
name = sys.argv[1]
r = json.load(open(f"/tmp/plan_{name}/result.json"))
out = {"format": "kinoplan.plan/1", "scenario": f"data/scenarios/{name}.json",
       "planner": r["planner"], "samples": r["samples"], "seed": r["seed"],
       "cost": r["cost"], "solution": r["solution"]}
json.dump(out, open(f"planning/testdata/plans/{name}_fmt_pff_1000_seed1.json", "w"),
          separators=(",", ":"))
PY
done
# Kinodynamic FMT*'s slow 300-sample plan of di_forest (the refinement's
# near-set regression test, planning/refine_test.cc).
bazel-bin/tools/plan --scenario=data/scenarios/di_forest.json --planner=fmt --samples=300 \
    --seed=1 --refine=false --out=/tmp/plan_di_forest_fmt >/dev/null
python3 - <<'PY'
import json
r = json.load(open("/tmp/plan_di_forest_fmt/result.json"))
out = {"format": "kinoplan.plan/1", "scenario": "data/scenarios/di_forest.json",
       "planner": r["planner"], "samples": r["samples"], "seed": r["seed"],
       "cost": r["cost"], "solution": r["solution"]}
json.dump(out, open("planning/testdata/plans/di_forest_fmt_300_seed1.json", "w"),
          separators=(",", ":"))
PY
