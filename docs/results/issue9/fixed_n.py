#!/usr/bin/env python3
"""Fixed-n runs (one batch, no time limit, no refinement) of issue 9's planners, 10 planner
seeds per world, and their summary.

  fixed_n.py run E OUT.csv [--worlds=0-49] [--planners=fmt_pff,fmt_pff_paper]
      for each world i, planner P, N in 250/500/1000/2000, seed S in 1..10:
      bazel-bin/tools/plan --scenario=E/scenarios/env_iii.json --planner=P --samples=N
        --seed=S --refine=false --out=TMP   (from the worktree root; run it under taskset)
      and appends world,planner,N,seed,cost (result.json's cost; inf when unsolved)
  fixed_n.py summary OUT.csv
      per world and planner the median over the seeds at each N, and the doublings where
      the median rises by more than 1 %
"""
import csv, json, math, os, statistics, subprocess, sys, tempfile

NS = [250, 500, 1000, 2000]
SEEDS = range(1, 11)


def run(env_dir, out_csv, worlds, planners):
    tmp = tempfile.mkdtemp(prefix="fixed_n_")
    new = not os.path.exists(out_csv)
    with open(out_csv, "a", newline="") as f:
        w = csv.writer(f)
        if new:
            w.writerow(["world", "planner", "N", "seed", "cost"])
        for i in worlds:
            scen = os.path.join(env_dir, "scenarios", "env_%03d.json" % i)
            for p in planners:
                for n in NS:
                    for s in SEEDS:
                        rc = subprocess.run(
                            ["bazel-bin/tools/plan", "--scenario=" + scen, "--planner=" + p,
                             "--samples=%d" % n, "--seed=%d" % s, "--refine=false",
                             "--out=" + tmp], stderr=subprocess.DEVNULL).returncode
                        if rc not in (0, 3):
                            sys.exit("plan exited %d on world %d %s N=%d seed=%d" % (rc, i, p, n, s))
                        with open(os.path.join(tmp, "result.json")) as r:
                            d = json.load(r)
                        cost = d["cost"] if d.get("solved") else math.inf
                        w.writerow([i, p, n, s, repr(cost)])
            f.flush()
            print("world %d done" % i, file=sys.stderr, flush=True)


def summary(out_csv):
    med = {}
    costs = {}
    with open(out_csv) as f:
        for row in csv.DictReader(f):
            costs.setdefault((row["planner"], int(row["world"]), int(row["N"])), []).append(
                float(row["cost"]))
    for (p, i, n), v in costs.items():
        assert len(v) == len(SEEDS), (p, i, n, len(v))
        med[(p, i, n)] = statistics.median(v)  # inf when half or more unsolved
    planners = sorted({k[0] for k in med})
    worlds = sorted({k[1] for k in med})
    print("world  " + "  ".join("%-34s" % ("%s median N=%s" % (p, "/".join(map(str, NS))))
                               for p in planners))
    rises = {p: [] for p in planners}
    for i in worlds:
        cells = []
        for p in planners:
            m = [med[(p, i, n)] for n in NS]
            for k in range(1, len(NS)):
                if m[k] > 1.01 * m[k - 1]:
                    rises[p].append((i, NS[k - 1], NS[k], m[k] / m[k - 1]))
            cells.append("%-34s" % " / ".join("%.3f" % x for x in m))
        print("%5d  " % i + "  ".join(cells))
    print()
    for p in planners:
        r = rises[p]
        print("%s: %d of %d doublings raise the 10-seed median by more than 1 %% (%d worlds)%s"
              % (p, len(r), len(worlds) * (len(NS) - 1), len({x[0] for x in r}),
                 "; worst x%.3f" % max(x[3] for x in r) if r else ""))
        for i, a, b, q in r:
            print("  world %d: N %d -> %d: x%.4f" % (i, a, b, q))
        for n in NS:
            v = [med[(p, i, n)] for i in worlds]
            fin = [x for x in v if math.isfinite(x)]
            print("  N=%d: median over worlds %.3f, geo-mean %.3f, worlds with a median %d/%d"
                  % (n, statistics.median(v), math.exp(statistics.fmean(map(math.log, fin))),
                     len(fin), len(v)))


def main(argv):
    if len(argv) >= 3 and argv[0] == "run":
        opts = dict(a[2:].split("=", 1) for a in argv[3:])
        a, b = opts.get("worlds", "0-49").split("-")
        run(argv[1], argv[2], range(int(a), int(b) + 1),
            opts.get("planners", "fmt_pff,fmt_pff_paper").split(","))
    elif len(argv) == 2 and argv[0] == "summary":
        summary(argv[1])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
