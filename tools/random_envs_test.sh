#!/usr/bin/env bash
# //tools:random_envs on a few double-integrator environments: the last JSON
# line, the files, determinism per (seed, index), re-running one environment
# with //tools:plan, and exit 2 on bad input.
# Usage: random_envs_test.sh path/to/random_envs path/to/plan
set -u
RANDOM_ENVS="$1"
PLAN="$2"
TMP="${TEST_TMPDIR:-$(mktemp -d)}"
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

COMMON=(--system=double_integrator_2d --samples=200 --seed=4)

# --- a normal run
out="$("$RANDOM_ENVS" "${COMMON[@]}" --count=3 --out="$TMP/a" 2>"$TMP/a.err")"
code=$?
[ "$code" -eq 0 ] || fail "run: exit $code: $(cat "$TMP/a.err")"
last="$(printf '%s\n' "$out" | tail -n 1)"
printf '%s' "$last" | grep -Eq '^\{.*\}$' || fail "last line is not a JSON object: $last"
for key in environments success_rate median_cost median_time_s check_failures solved; do
  printf '%s' "$last" | grep -q "\"$key\":" || fail "key $key missing: $last"
done
printf '%s' "$last" | grep -q '"environments":3[,}]' || fail "environments != 3: $last"
printf '%s' "$last" | grep -q '"check_failures":0[,}]' || fail "check failures: $last"
grep -q 'ETA' "$TMP/a.err" || fail "no progress line with ETA on stderr"
[ "$(grep -c 'ETA' "$TMP/a.err")" -eq 3 ] || fail "want one progress line per environment"

for f in envs.csv summary.json random_envs.svg scenarios/env_000.json scenarios/env_001.json \
         scenarios/env_002.json; do
  [ -s "$TMP/a/$f" ] || fail "missing or empty $f"
done
[ ! -e "$TMP/a/scenarios/env_003.json" ] || fail "more scenarios than --count"
[ "$(head -n 1 "$TMP/a/envs.csv")" = \
  "index,name,status,solved,check_ok,cost,time_s,tree_size,planner_seed,raw_cost,refined,refine_s" ] ||
  fail "envs.csv header: $(head -n 1 "$TMP/a/envs.csv")"
[ "$(wc -l <"$TMP/a/envs.csv")" -eq 4 ] || fail "envs.csv should have 3 rows"
# success_rate = rows with solved and check_ok / 3.
ok_rows="$(awk -F, 'NR > 1 && $4 == 1 && $5 == 1' "$TMP/a/envs.csv" | wc -l)"
printf '%s' "$last" | grep -q "\"solved\":$ok_rows[,}]" || fail "solved != $ok_rows rows: $last"
grep -q '"format": "kinoplan.random_envs/1"' "$TMP/a/summary.json" || fail "summary format"
grep -q '"failures"' "$TMP/a/summary.json" || fail "summary has no failures list"
[ "$(grep -c '<svg' "$TMP/a/random_envs.svg")" -eq 4 ] ||
  fail "random_envs.svg should hold 3 environment pictures in one"
grep -q '"kinoplan.scenario/1"' "$TMP/a/scenarios/env_002.json" || fail "scenario format"

# --- environment i does not depend on --count; rows agree except the time
"$RANDOM_ENVS" "${COMMON[@]}" --count=2 --out="$TMP/b" >/dev/null 2>&1 || fail "second run failed"
for i in 000 001; do
  cmp -s "$TMP/a/scenarios/env_$i.json" "$TMP/b/scenarios/env_$i.json" ||
    fail "env_$i differs between --count=3 and --count=2"
done
cut -d, -f1-6,8,9 "$TMP/a/envs.csv" | head -n 3 >"$TMP/a.rows"
cut -d, -f1-6,8,9 "$TMP/b/envs.csv" >"$TMP/b.rows"
cmp -s "$TMP/a.rows" "$TMP/b.rows" || fail "envs.csv rows differ: $(diff "$TMP/a.rows" "$TMP/b.rows")"

# --- each environment has its own planner seed
[ "$(cut -d, -f9 "$TMP/a/envs.csv" | tail -n +2 | tr '\n' ' ')" = "400000 400001 400002 " ] ||
  fail "planner seeds: $(cut -d, -f9 "$TMP/a/envs.csv" | tr '\n' ' ')"

# --- re-running environment 1 with //tools:plan and its seed gives the same cost
row="$(awk -F, 'NR == 3' "$TMP/a/envs.csv")"
"$PLAN" --scenario="$TMP/a/scenarios/env_001.json" --planner=fmt_pff --samples=200 --refine=false \
  --seed="$(echo "$row" | cut -d, -f9)" --out="$TMP/plan1" >/dev/null 2>&1
plan_code=$?
if [ "$(echo "$row" | cut -d, -f4)" = "1" ]; then
  [ "$plan_code" -eq 0 ] || fail "plan on env_001.json: exit $plan_code"
  want="$(echo "$row" | cut -d, -f6)"
  got="$(sed -n 's/^ "cost": \([^,]*\),$/\1/p' "$TMP/plan1/result.json")"  # top level (indent 1)
  awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * b) }' ||
    fail "plan cost $got != random_envs cost $want"
else
  [ "$plan_code" -eq 3 ] || fail "plan on unsolved env_001.json: exit $plan_code, want 3"
fi

# --- --refine: every solved environment refined, never costlier, still checked
out="$("$RANDOM_ENVS" "${COMMON[@]}" --count=2 --refine --out="$TMP/r" 2>"$TMP/r.err")"
code=$?
[ "$code" -eq 0 ] || fail "--refine run: exit $code: $(cat "$TMP/r.err")"
printf '%s' "$out" | tail -n 1 | grep -q '"check_failures":0[,}]' || fail "--refine check failures: $out"
printf '%s' "$out" | tail -n 1 | grep -q '"refine":true' || fail "--refine not reported: $out"
awk -F, 'NR > 1 && $4 == 1 { if (!($11 == 1 && $6 <= $10 && $6 < $10 * 0.999)) bad = 1 }
         END { exit bad }' "$TMP/r/envs.csv" ||
  fail "refined costs not below the raw ones: $(cat "$TMP/r/envs.csv")"
cut -d, -f10 "$TMP/r/envs.csv" | tail -n +2 >"$TMP/r.raw"
cut -d, -f6 "$TMP/a/envs.csv" | head -n 3 | tail -n +2 >"$TMP/a.first2"
cmp -s "$TMP/r.raw" "$TMP/a.first2" || fail "raw_cost with --refine != cost without"

# --- bad input: exit 2, a message, nothing on stdout
expect_bad() {  # DESCRIPTION ARGS...
  local desc="$1"
  shift
  local o
  o="$("$RANDOM_ENVS" "$@" 2>"$TMP/bad.err")"
  local c=$?
  [ "$c" -eq 2 ] || fail "$desc: exit $c, want 2"
  [ -s "$TMP/bad.err" ] || fail "$desc: no message on stderr"
  [ -z "$o" ] || fail "$desc: stdout not empty: $o"
}
expect_bad "unknown flag" "${COMMON[@]}" --count=1 --out="$TMP/c" --bogus=1
expect_bad "bad number" "${COMMON[@]}" --count=x --out="$TMP/c"
expect_bad "count 0" "${COMMON[@]}" --count=0 --out="$TMP/c"
expect_bad "count too large" "${COMMON[@]}" --count=100001 --out="$TMP/c"
expect_bad "unknown system" --system=boat --count=1 --out="$TMP/c"
expect_bad "unknown planner" "${COMMON[@]}" --planner=astar --count=1 --out="$TMP/c"
expect_bad "no --out" "${COMMON[@]}" --count=1
expect_bad "empty obstacle range" "${COMMON[@]}" --min_obstacles=5 --max_obstacles=2 --out="$TMP/c"

if [ "$fails" -ne 0 ]; then
  echo "$fails failure(s)" >&2
  exit 1
fi
echo "PASS"
