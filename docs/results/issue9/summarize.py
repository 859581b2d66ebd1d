#!/usr/bin/env python3
"""Summary of //tools:compare runs (issue 9): per run directory, fmt_pff's median
cost at its reference points (the compare rule: 10 times on a log grid from the
time more than half the seeds have a solution to its last logged time) against
every other series; over many runs (random worlds) the counts and geo-means.

  summarize.py DIR...            one line per DIR, then the summary
"""
import csv, math, os, statistics, sys

INF = math.inf


def load(d):
    runs = {}
    with open(os.path.join(d, "compare.csv")) as f:
        for row in csv.DictReader(f):
            cost = float(row["cost"]) if row["cost"] else INF
            runs.setdefault(row["planner"], []).append(
                (int(row["seed"]), int(row["samples"]), float(row["time_s"]), cost))
    return runs


ANYTIME = {"fmt_pff", "kino_rrt_star"}


def cost_at(rs, anytime, seed, t):
    best, best_n = INF, -1
    for s, n, tt, c in rs:
        if s != seed or tt > t:
            continue
        if anytime:
            best = min(best, c)
        elif n > best_n:
            best_n, best = n, c
    return best


def median(v):
    v = sorted(v)
    pos = 0.5 * (len(v) - 1)
    lo, hi = math.floor(pos), math.ceil(pos)
    if not math.isfinite(v[hi]):
        return INF
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def median_at(rs, name, seeds, t):
    return median([cost_at(rs, name in ANYTIME, s, t) for s in seeds])


def points(rs, seeds):
    firsts = sorted(min([tt for s, n, tt, c in rs if s == k and math.isfinite(c)] or [INF])
                    for k in seeds)
    first = firsts[len(firsts) // 2]
    last = max(tt for s, n, tt, c in rs if math.isfinite(c))
    if not math.isfinite(first):
        return []
    return [first * (last / first) ** (i / 9) for i in range(10)]


def main(dirs):
    others = None
    summary = {}
    fixed_times = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
    at_time = {}
    for d in dirs:
        runs = load(d)
        seeds = sorted({r[0] for r in runs["fmt_pff"]})
        names = [p for p in runs if p != "fmt_pff"]
        others = names
        pts = points(runs["fmt_pff"], seeds)
        line = [os.path.basename(d.rstrip("/"))]
        for p in names:
            fails, worst, rows = 0, INF, 0
            for t in pts:
                c = median_at(runs["fmt_pff"], "fmt_pff", seeds, t)
                o = median_at(runs[p], p, seeds, t)
                if math.isfinite(c) and math.isfinite(o):
                    rows += 1
                    worst = min(worst, o / c)
                    fails += o < c
            s = summary.setdefault(p, [0, 0, []])
            s[0] += 1
            s[1] += fails == 0 and rows > 0
            if rows:
                s[2].append(worst)
            line.append("%s: %d/%d points ok, min ratio %.3f" % (p, rows - fails, rows, worst))
        c_first = median_at(runs["fmt_pff"], "fmt_pff", seeds, pts[0]) if pts else INF
        c_last = median_at(runs["fmt_pff"], "fmt_pff", seeds, pts[-1]) if pts else INF
        line.append("fmt_pff %.4g -> %.4g" % (c_first, c_last))
        for t in fixed_times:
            for p in ["fmt_pff"] + names:
                at_time.setdefault((t, p), []).append(median_at(runs[p], p, seeds, t))
        print("  ".join(line))
    print()
    for p, (n, ok, worst) in summary.items():
        print("vs %s: fmt_pff median <= at every fmt_pff point in %d of %d worlds; "
              "worst min ratio %.3f" % (p, ok, n, min(worst) if worst else INF))
    print()
    print("| t [s] | " + " | ".join(["fmt_pff"] + others) + " | fmt_pff <= " +
          " | fmt_pff <= ".join(others) + " |")
    print("|" + " --- |" * (2 + 2 * len(others) - 1))
    for t in fixed_times:
        cols = ["fmt_pff"] + others
        vals = [at_time[(t, p)] for p in cols]
        both = [i for i in range(len(vals[0])) if all(math.isfinite(v[i]) for v in vals)]
        gm = [math.exp(statistics.fmean(math.log(v[i]) for i in both)) if both else INF
              for v in vals]
        wins = []
        for v in vals[1:]:
            k = [i for i in range(len(v)) if math.isfinite(v[i]) and math.isfinite(vals[0][i])]
            wins.append("%d/%d" % (sum(vals[0][i] <= v[i] for i in k), len(k)))
        print("| %g | " % t + " | ".join("%.3f" % g if math.isfinite(g) else "—" for g in gm) +
              " | " + " | ".join(wins) + " |  (geo-mean over the %d worlds where all have a median)" % len(both))


if __name__ == "__main__":
    main(sys.argv[1:])
