#!/usr/bin/env python3
"""Plans the car through car_forest with kinoplan's FMT*PFF and draws it.

    tools/dev.sh python examples/python/plan_and_plot.py [OUT.png]

(dev.sh builds the module and runs this with Debian's python3 and the
module on PYTHONPATH.) Writes obstacles, the search tree, the planner's
solution (dashed red) and the refined one (blue) into OUT.png (default
out/python/plan_and_plot.png) and prints the plan's summary.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Rectangle

import kinoplan


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/python/plan_and_plot.png"
    scenario = kinoplan.load_scenario("data/scenarios/car_forest.json")
    r = kinoplan.plan(scenario, planner="fmt_pff", samples=1000, seed=1)
    print(f"{scenario.name}: {r.status}, cost {r.cost:.4f} (planner {r.refinement['cost_before']:.4f}, "
          f"refinement: {r.refinement['status']}), {r.planning_time_s:.3f} s, "
          f"tree {r.tree_size} nodes, solution check: {r.solution_check}")
    if not r.solved:
        return 3

    d = scenario.to_dict()
    fig, ax = plt.subplots(figsize=(7, 7))
    lo, hi = d["workspace"]["min"], d["workspace"]["max"]
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    for o in d["obstacles"]:
        if "circle" in o:
            ax.add_patch(Circle(o["circle"]["center"], o["circle"]["radius"], color="0.55"))
        else:
            (x0, y0), (x1, y1) = o["box"]["min"], o["box"]["max"]
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color="0.55"))
    for path in r.tree_paths:
        ax.plot(path[:, 0], path[:, 1], color="#9ab", linewidth=0.4)
    ax.plot(r.raw_x[:, 0], r.raw_x[:, 1], "--", color="#e0201b", linewidth=1.5, label="planner")
    ax.plot(r.x[:, 0], r.x[:, 1], color="#1f3fbf", linewidth=2.0, label="refined")
    goal = d["goal"]
    ax.add_patch(Circle(goal["position"], goal["tolerance"], fill=False, color="green"))
    ax.plot(d["start"][0], d["start"][1], "ko")
    ax.legend(loc="upper left")
    ax.set_title(f"{scenario.name}: fmt_pff, 1000 samples, seed 1, cost {r.cost:.3f}")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)  # never a half-written picture under the final name
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
