#!/usr/bin/env python3
"""Median cost at fixed times from compare's compare.csv files (docs/results/ompl/run.sh).

usage: table.py DIR [OURS_BUDGET]   (DIR/<scenario>/compare.csv for each scenario run)

OURS_BUDGET (run.sh cpu: 1): kinoplan's series ran with that budget only, so
their cells at later times print "(ran 1 s)" instead of carrying the value on.

A series' cost at time t for one seed is its best cost logged by t (compare's
rule for anytime series; a series refined after the run has one row per seed
at planning + refinement time). Median over the seeds; "—" when half or more
of them have no solution by t. Prints the markdown table and the ratio of
fmt_pff's median at 0.5 s to ompl_sst's at 10 s (raw and refined).
"""
import csv
import math
import os
import sys

TIMES = [0.1, 0.5, 1.0, 5.0, 10.0, math.inf]  # inf: at the end (after a refinement)
SCENARIOS = ["di_forest", "di_walls", "car_forest", "car_walls"]
ORDER = ["fmt_pff", "fmt_pff+refine", "kino_rrt_star", "kino_rrt_star+refine",
         "ompl_sst", "ompl_rrt", "ompl_kpiece"]


def median(v):
    v = sorted(v)
    n = len(v)
    m = v[(n - 1) // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])
    return m


def cost_at(rows, seed, t):
    best = math.inf
    for r in rows:
        if r["seed"] == seed and r["time_s"] <= t and r["cost"] is not None:
            best = min(best, r["cost"])
    return best


def main():
    root = sys.argv[1]
    ours_budget = float(sys.argv[2]) if len(sys.argv) > 2 else math.inf
    out = ["| scenario | planner | " + " | ".join("%g s" % t if math.isfinite(t) else "end" for t in TIMES) + " |",
           "| --- | --- | " + " | ".join("---" for _ in TIMES) + " |"]
    ratios = []
    for sc in SCENARIOS:
        path = os.path.join(root, sc, "compare.csv")
        if not os.path.exists(path):
            continue
        series = {}
        with open(path) as f:
            for r in csv.DictReader(f):
                series.setdefault(r["planner"], []).append({
                    "seed": int(r["seed"]), "time_s": float(r["time_s"]),
                    "cost": float(r["cost"]) if r["cost"] else None})
        seeds = sorted({r["seed"] for rows in series.values() for r in rows})
        med = {}
        for name in ORDER:
            if name not in series:
                continue
            cells = []
            for t in TIMES:
                m = median([cost_at(series[name], s, t) for s in seeds])
                med[(name, t)] = m
                if not name.startswith("ompl_") and t > ours_budget and math.isfinite(t):
                    cells.append("(ran %g s)" % ours_budget)
                else:
                    cells.append("%.2f" % m if math.isfinite(m) else "—")
            out.append("| %s | `%s` | %s |" % (sc, name, " | ".join(cells)))
        sst10 = med.get(("ompl_sst", 10.0), math.inf)
        for name in ["fmt_pff", "fmt_pff+refine"]:
            fp = med.get((name, 0.5), math.inf)
            ratios.append((sc, name, fp, sst10, fp / sst10 if math.isfinite(fp) and math.isfinite(sst10) else math.nan))
    print("\n".join(out))
    print()
    print("| scenario | planner | median cost at 0.5 s | ompl_sst median at 10 s | ratio |")
    print("| --- | --- | --- | --- | --- |")
    for sc, name, fp, sst, ratio in ratios:
        print("| %s | `%s` | %.2f | %.2f | **%.3f** |" % (sc, name, fp, sst, ratio))


if __name__ == "__main__":
    main()
