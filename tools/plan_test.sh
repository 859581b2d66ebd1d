#!/usr/bin/env bash
# Outputs and exit codes of //tools:plan, the thin planner binaries and
# //tools:compare.
#   plan_test.sh PLAN FMT_PFF FMT_STAR KINO_RRT_STAR COMPARE DI_FOREST DI_WALLS ENCLOSED
set -euo pipefail
PLAN=$1 FMT_PFF=$2 FMT_STAR=$3 KINO=$4 COMPARE=$5 FOREST=$6 WALLS=$7 ENCLOSED=$8
T="${TEST_TMPDIR:-$(mktemp -d)}"
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_rc() {  # expected_rc command...
  local want=$1; shift
  set +e; "$@" >"$T/stdout" 2>"$T/stderr"; local rc=$?; set -e
  [[ $rc == "$want" ]] || { cat "$T/stdout" "$T/stderr" >&2; fail "rc $rc, want $want: $*"; }
}

# A solved plan: result.json with the documented fields, a checked solution, plan.svg.
# --refine=false: the planner's own output (the refined default is tested below).
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=3 --refine=false \
  --out="$T/a"
# A run shorter than --progress_s (default 2 s) prints no progress line.
! grep -q ': expanding' "$T/stderr" || fail "progress line in a short run"
python3 - "$T/a/result.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["scenario", "planner", "seed", "samples", "solved", "cost", "planning_time_s",
          "tree_size", "solution", "status", "message", "radius", "counters", "timing",
          "refinement"]:
    assert k in j, k
assert j["refinement"] == {"applied": False, "status": "off"}, j["refinement"]
assert "raw_solution" not in j
assert j["solved"] is True and j["status"] == "solved", j["status"]
assert j["solution_check"] == "ok", j["solution_check"]
assert j["scenario"] == "di_forest" and j["planner"] == "fmt_pff" and j["seed"] == 3
s = j["solution"]
assert len(s["t"]) == len(s["x"]) == len(s["u"]) > 10
assert all(len(x) == 4 for x in s["x"]) and all(len(u) == 2 for u in s["u"])
t = s["t"]
assert all(b - a <= 0.05 + 1e-12 for a, b in zip(t, t[1:]))
dups = [i for i in range(len(t) - 1) if t[i] == t[i + 1]]
assert dups, "a PFF chain has control jumps at its edge boundaries"
for i in dups:
    assert s["x"][i] == s["x"][i + 1] and s["u"][i] != s["u"][i + 1]
PY
# Streams: plan's summary is for people (stderr); nothing on stdout.
[[ ! -s "$T/stdout" ]] || fail "plan printed on stdout: $(cat "$T/stdout")"
grep -q "^fmt_pff: solved, cost" "$T/stderr" || fail "no summary line on stderr"
# The DI steering has no model range: nothing capped, nothing announced.
grep -q radius_capped "$T/a/result.json" && fail "radius_capped without a cap"
grep -q "<polyline" "$T/a/plan.svg" || fail "plan.svg has no polylines"
grep -q "#e0201b" "$T/a/plan.svg" || fail "plan.svg has no solution colour"

# The default refines: the final cost is the refined one, never above the
# planner's, and what is written passed the independent check; the raw
# solution is kept beside it; plan.svg draws both.
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=3 --out="$T/r"
python3 - "$T/a/result.json" "$T/r/result.json" <<'PY'
import json, sys
raw, ref = (json.load(open(p)) for p in sys.argv[1:])
f = ref["refinement"]
for k in ["applied", "status", "cost_before", "cost_after", "time_s", "intervals", "iterations"]:
    assert k in f, k
assert f["applied"] is True and f["status"] == "refined", f
assert abs(f["cost_before"] - raw["cost"]) <= 1e-9 * raw["cost"], (f["cost_before"], raw["cost"])
assert ref["cost"] == f["cost_after"] < raw["cost"], (ref["cost"], raw["cost"])
assert ref["solution_check"] == "ok", ref["solution_check"]
assert ref["raw_solution"] == raw["solution"]
assert ref["solution"] != raw["solution"]
assert ref["planning_time_s"] >= ref["timing"]["refine_s"] > 0, "planning time includes the refinement"
t = ref["solution"]["t"]
assert all(b - a <= 0.05 + 1e-12 for a, b in zip(t, t[1:]))
PY
grep -q "#1f3fbf" "$T/r/plan.svg" || fail "plan.svg has no refined solution"
grep -q "#e0201b" "$T/r/plan.svg" || fail "plan.svg has no planner solution"

# Determinism: identical apart from the timing fields; run b also reports
# progress on stderr (a line at every step), which must change nothing.
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=3 --refine=false \
  --progress_s=0.000001 --out="$T/b"
grep -Eq '^fmt_pff: expanding [0-9]+ / 402 \([0-9.]+ %\), [0-9.]+ s elapsed, ETA [0-9]+ s$' \
  "$T/stderr" || { cat "$T/stderr" >&2; fail "no progress line with --progress_s"; }
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --progress_s=-1 --out="$T/x"
grep -q -- "--progress_s" "$T/stderr" || fail "bad --progress_s not named"
# The refinement's time budget: when it passes, the raw plan with the reason.
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=3 \
  --refine_time_limit=0.0005 --out="$T/rt"
python3 - "$T/rt/result.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["refinement"]["applied"] is False, j["refinement"]
assert "time limit" in j["refinement"]["status"], j["refinement"]
assert j["solution_check"] == "ok"
PY
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --refine_time_limit=0 --out="$T/x"
grep -q -- "--refine_time_limit" "$T/stderr" || fail "bad --refine_time_limit not named"
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=4 --refine=false \
  --out="$T/c"
expect_rc 0 "$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=400 --seed=3 --out="$T/r2"
python3 - "$T/a/result.json" "$T/b/result.json" "$T/c/result.json" "$T/r/result.json" \
  "$T/r2/result.json" <<'PY'
import json, sys
def strip(p):
    j = json.load(open(p))
    for k in ["planning_time_s", "timing"]:
        del j[k]
    j["refinement"].pop("time_s", None)
    return j
r, r2 = strip(sys.argv[4]), strip(sys.argv[5])
assert r == r2, "refinement must be deterministic too"
a, b, c = (strip(p) for p in sys.argv[1:4])
assert a == b, "same inputs and seed must give the same result.json"
assert a["solution"] != c["solution"], "another seed should give another plan"
PY

# The thin binaries fix the planner and take the same flags.
for pair in "$FMT_STAR:fmt" "$KINO:kino_rrt_star" "$FMT_PFF:fmt_pff"; do
  bin=${pair%:*} name=${pair##*:}
  expect_rc 0 "$bin" --scenario="$WALLS" --samples=1200 --seed=1 --out="$T/$name"
  grep -q "\"planner\": \"$name\"" "$T/$name/result.json" || fail "$name: planner field"
  grep -q '"solution_check": "ok"' "$T/$name/result.json" || fail "$name: check"
done
expect_rc 2 "$FMT_STAR" --scenario="$WALLS" --planner=fmt_pff --out="$T/x"

# No solution: exit 3, quickly, with a message and a result.json.
start=$(date +%s)
expect_rc 3 "$PLAN" --scenario="$ENCLOSED" --planner=fmt_pff --samples=1000 --out="$T/enc"
(( $(date +%s) - start < 20 )) || fail "enclosed goal took too long"
grep -qi "no solution" "$T/stderr" || fail "no message for the enclosed goal"
grep -q '"solved": false' "$T/enc/result.json" || fail "enclosed result.json"
expect_rc 3 "$KINO" --scenario="$ENCLOSED" --samples=300 --out="$T/enc2"

# Bad input: exit 2 with a message.
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=rrt --out="$T/x"
grep -q "unknown planner" "$T/stderr" || fail "unknown planner message"
# The binary's name is not the planner's: a hint names the planner.
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt_star --out="$T/x"
grep -q -- "--planner=fmt?" "$T/stderr" || fail "no hint for --planner=fmt_star: $(cat "$T/stderr")"
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt --samples=ten --out="$T/x"
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt --samples=0 --out="$T/x"
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt --radius=-1 --out="$T/x"
expect_rc 2 "$PLAN" --scenario="$FOREST" --planner=fmt --no_such_flag=1 --out="$T/x"
expect_rc 2 "$PLAN" --scenario="$T/missing.json" --planner=fmt --out="$T/x"
echo '{"format": "kinoplan.scenario/1"' > "$T/broken.json"
expect_rc 2 "$PLAN" --scenario="$T/broken.json" --planner=fmt --out="$T/x"
expect_rc 2 "$PLAN" --planner=fmt --out="$T/x"

# compare: a tiny sweep writes its three files; bad planners exit 2.
expect_rc 0 "$COMPARE" --scenario="$FOREST" --planners=fmt_pff,fmt_pff_paper,fmt,kino_rrt_star \
  --seeds=2 --samples_list=200,400 --time_limit=0.3 --out="$T/cmp"
[[ ! -s "$T/stdout" ]] || fail "compare writes people's text to stdout"
cp "$T/stderr" "$T/cmp.txt"
head -1 "$T/cmp/compare.csv" | grep -q "planner,seed,samples,time_s,cost" || fail "csv header"
grep -q "^fmt_pff_paper,2,400," "$T/cmp/compare.csv" || fail "csv rows (fixed n)"
grep -q "^fmt_pff,2," "$T/cmp/compare.csv" || fail "csv rows (anytime)"
grep -q "claim" "$T/cmp.txt" || fail "claim line"
! grep -q "inf" "$T/cmp.txt" || fail "a table prints inf"
grep -q "<polygon" "$T/cmp/compare.svg" || fail "compare.svg band"
grep -q "planning time" "$T/cmp/compare.svg" || fail "compare.svg axis label"
expect_rc 2 "$COMPARE" --scenario="$FOREST" --planners=fmt_pff,astar --seeds=2 --out="$T/cmp2"
echo PASS
