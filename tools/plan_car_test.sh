#!/usr/bin/env bash
# FMT*PFF plans the car with the shipped learned steering (//models:car, the
# default of --model_dir): on car_forest and car_walls the plan is
# solved and passes the independent solution check (re-simulation, collisions
# at 0.01 s, goal tolerance, no gaps, cost = integral) after the default
# refinement, which lowered its cost; the same seed gives
# the same result.json (timings aside); a missing model directory and a cost
# the models were not trained for exit 2 with a message.
#   plan_car_test.sh PLAN CAR_FOREST CAR_WALLS COMPARE
set -euo pipefail
PLAN=$1 FOREST=$2 WALLS=$3 COMPARE=$4
T="${TEST_TMPDIR:-$(mktemp -d)}"
fail() { echo "FAIL: $*" >&2; exit 1; }

for sc in "$FOREST" "$WALLS"; do
  name=$(basename "$sc" .json)
  "$PLAN" --scenario="$sc" --planner=fmt_pff --samples=600 --seed=2 --out="$T/$name" >/dev/null
  "$PLAN" --scenario="$sc" --planner=fmt_pff --samples=600 --seed=2 --out="$T/${name}_again" >/dev/null
  python3 - "$T/$name/result.json" "$T/${name}_again/result.json" "$name" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["solved"] is True, a["message"]
assert a["solution_check"] == "ok", a["solution_check"]
assert a["scenario"] == sys.argv[3]
x = a["solution"]["x"]
gx, gy = (19, 19) if sys.argv[3] == "car_forest" else (3, 18)
assert ((x[-1][0] - gx) ** 2 + (x[-1][1] - gy) ** 2) ** 0.5 <= 0.3
assert all(abs(s[3]) <= 2 + 1e-9 for s in x), "speed limit"
assert all(abs(c) <= 2 + 1e-12 for u in a["solution"]["u"] for c in u), "control limits"
f = a["refinement"]
assert f["applied"] is True, f
assert a["cost"] == f["cost_after"] <= f["cost_before"], f
for r in (a, b):
    r.pop("timing", None); r.pop("planning_time_s", None); r.pop("anytime", None)
    r.pop("out", None); r["refinement"].pop("time_s", None)
assert a == b, "same seed, different result"
print(sys.argv[3], "cost", a["cost"], "tree", a["tree_size"])
PY
done

set +e
"$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=100 --model_dir="$T/none" --out="$T/x" \
  >/dev/null 2>"$T/err1"
rc1=$?
python3 -c "
import json, sys
d = json.load(open('$FOREST')); d['cost']['time_weight'] = 2.0
json.dump(d, open('$T/cost2.json', 'w'))"
"$PLAN" --scenario="$T/cost2.json" --planner=fmt_pff --samples=100 --out="$T/y" >/dev/null 2>"$T/err2"
rc2=$?
set -e
[[ $rc1 == 2 ]] || fail "missing models: rc $rc1"
grep -q "none/controller.kpnn" "$T/err1" || { cat "$T/err1"; fail "message does not name the file"; }
[[ $rc2 == 2 ]] || fail "untrained cost: rc $rc2"
grep -q "trained for time_weight 1" "$T/err2" || { cat "$T/err2"; fail "message does not say why"; }
# Caps are announced: --radius beyond the learned steering's training range
# is clamped to problem.max_radius, on stderr and in result.json.
"$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=200 --radius=10 --refine=false \
  --out="$T/cap" >"$T/cap.out" 2>"$T/cap.err" || [[ $? == 3 ]]
grep -q "radius capped: --radius=10 -> " "$T/cap.err" || { cat "$T/cap.err"; exit 1; }
[[ ! -s "$T/cap.out" ]] || { echo "plan printed on stdout"; exit 1; }
python3 - "$T/cap/result.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
c = j["radius_capped"]
assert c["requested"] == 10 and c["used"] == j["radius"] < 10, c
assert "training range" in c["by"], c
PY
"$PLAN" --scenario="$FOREST" --planner=fmt_pff --samples=200 --radius=1.5 --refine=false \
  --out="$T/nocap" >/dev/null 2>"$T/nocap.err" || [[ $? == 3 ]]
grep -q "radius capped" "$T/nocap.err" && { echo "a cap announced below the range"; exit 1; }
grep -q radius_capped "$T/nocap/result.json" && { echo "radius_capped below the range"; exit 1; }
# compare refuses a planner that does not apply (kinodynamic FMT* needs a
# full TPBVP, the learned car steering has none) before it plans anything.
set +e
"$COMPARE" --scenario="$FOREST" --planners=fmt_pff,fmt --seeds=1 --out="$T/cmp" >/dev/null 2>"$T/err3"
rc3=$?
set -e
[[ $rc3 == 2 ]] || { cat "$T/err3"; fail "compare with an inapplicable planner: rc $rc3"; }
grep -q "fmt does not apply" "$T/err3" || { cat "$T/err3"; fail "message does not name the planner"; }
grep -q "applicable: fmt_pff" "$T/err3" || { cat "$T/err3"; fail "message does not list what applies"; }
! grep -q "seed 1" "$T/err3" || fail "compare planned before refusing"
[[ ! -e "$T/cmp/compare.csv" ]] || fail "compare wrote output before refusing"
echo PASS
