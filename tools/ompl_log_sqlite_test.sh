#!/usr/bin/env bash
# compare --ompl_log, read by OMPL's own reader: Debian's ompl-demos ships
# ompl_benchmark_statistics (OMPL 1.5.2's scripts/ompl_benchmark_statistics.py,
# run with /usr/bin/python3), which must turn the log into its SQLite
# database with every planner, every run and the progress rows.
set -euo pipefail
COMPARE=$1 FOREST=$2
T="${TEST_TMPDIR:-$(mktemp -d)}"
fail() { echo "FAIL: $*" >&2; exit 1; }
STATS=/usr/bin/ompl_benchmark_statistics
[[ -x $STATS ]] || fail "$STATS missing: install Debian's ompl-demos (tools/dev.sh setup)"
"$COMPARE" --scenario="$FOREST" --planners=fmt_pff_paper,kino_rrt_star,ompl_rrt,ompl_kpiece \
  --seeds=2 --samples_list=200 --time_limit=0.3 --out="$T/cmp" --ompl_log="$T/cmp/di.log" \
  2>"$T/stderr" || { cat "$T/stderr"; fail "compare"; }
/usr/bin/python3 "$STATS" "$T/cmp/di.log" -d "$T/bench.db" >"$T/stats.txt" 2>&1 \
  || { cat "$T/stats.txt"; fail "ompl_benchmark_statistics refused the log"; }
/usr/bin/python3 - "$T/bench.db" "$T/cmp/compare.csv" <<'PY' || fail "database contents"
import csv, sqlite3, sys
c = sqlite3.connect(sys.argv[1]).cursor()
assert c.execute("select name, runcount, timelimit from experiments").fetchall() == [("di_forest", 2, 0.3)]
names = [n for (n,) in c.execute("select name from plannerConfigs order by id")]
assert names == ["fmt_pff_paper_n200", "kino_rrt_star", "ompl_rrt", "ompl_kpiece"], names
for (n,) in c.execute("select count(*) from runs group by plannerid").fetchall():
    assert n == 2, n
# every solved run: exact solution, passed the independent check, its cost in compare.csv
costs = {}
for r in csv.DictReader(open(sys.argv[2])):
    if r["cost"]:
        costs.setdefault((r["planner"], int(r["seed"])), []).append(float(r["cost"]))
rows = c.execute("select p.name, r.best_cost, r.status, r.correct_solution from runs r "
                 "join plannerConfigs p on p.id = r.plannerid where r.solved = 1").fetchall()
assert rows, "no solved run"
for name, cost, status, correct in rows:
    assert status == 6 and correct == 1, (name, status, correct)
    planner = name.rsplit("_n", 1)[0] if name.startswith("fmt_pff_paper") else name
    assert any(abs(cost - x) <= 1e-6 * x for (p, s), xs in costs.items() if p == planner for x in xs), (name, cost)
# progress rows for the anytime planners only
prog = dict(c.execute("select p.name, count(*) from progress g join runs r on r.id = g.runid "
                      "join plannerConfigs p on p.id = r.plannerid group by p.name").fetchall())
assert set(prog) == {"kino_rrt_star", "ompl_rrt", "ompl_kpiece"}, prog
print("ok", names, prog)
PY
echo PASS
