#!/usr/bin/env bash
# The soak (issue 10, item 4): N random planning problems through //tools:plan.
#
#   soak.sh PLAN RANDOM_ENVS N [FIRST]      (runs FIRST .. FIRST+N-1, FIRST = 0)
#   env: SOAK_SEED (1), SOAK_TIMEOUT seconds per command (300), SOAK_OUT
#        (a directory for the runs; $TEST_TMPDIR or a new temporary one),
#        SOAK_MODEL_DIR (plan --model_dir; "" = the shipped models)
#
# Run i draws everything from a generator seeded by (SOAK_SEED, i) alone, so
# any run is reproduced on its own (the failure line prints its commands):
#  - a random environment: //tools:random_envs --count=1 (which writes it to
#    scenarios/env_000.json, and itself plans it with fmt_pff, 30 samples)
#    with a random system (double integrator or car), seed, obstacle count
#    range (0..20), box share (0, 0.5, 1), circle radii (0.3..2.0 m) and
#    robot radius (0, 0.2 m) (a layout the generator finds too tight is
#    counted as "environment refused");
#  - one plan of it: a random planner among those that apply to the system
#    (double integrator: fmt_pff, fmt_pff_paper, fmt, kino_rrt_star; car:
#    fmt_pff, fmt_pff_paper), samples (iterations) 50..800, planner seed,
#    --refine true or false.
# A run passes when every command exits 0 (plan: its solution passed the
# independent check — plan exits 1 otherwise — and result.json says
# solution_check "ok"), 3 (no solution) or 2 (a refusal, with its
# "error:" message), within SOAK_TIMEOUT, with no sanitizer report on
# stderr. Anything else is a FAIL line with the reproducing commands (also
# in SOAK_OUT/failures.txt). Last line: runs, outcomes, failures, rate
# (also when stopped early by SIGINT or SIGTERM, then exit 1).
# Exit 1 if any run failed.
set -uo pipefail
PLAN="$1"
GEN="$2"
N="$3"
FIRST="${4:-0}"
SEED="${SOAK_SEED:-1}"
TO="${SOAK_TIMEOUT:-300}"
OUT="${SOAK_OUT:-${TEST_TMPDIR:-$(mktemp -d)}/soak}"
mkdir -p "$OUT"
: >"$OUT/failures.txt"
# The sanitizers abort on their first report (as --config=asan/ubsan's test_env).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
MODEL=()
[[ -n "${SOAK_MODEL_DIR:-}" ]] && MODEL=(--model_dir="$SOAK_MODEL_DIR")

declare -A count=()
failures=0
t0=$(date +%s)

# Prints the failure and its commands; $1 = what went wrong.
fail() {
  failures=$((failures + 1))
  {
    echo "FAIL run $i: $1"
    echo "  $(printf '%q ' "${gen[@]}")"
    [[ ${#plan[@]} -gt 0 ]] && echo "  $(printf '%q ' "${plan[@]}")"
    grep -m3 -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error|BUG|contract' "$dir/err" \
      | sed 's/^/  | /'
  } | tee -a "$OUT/failures.txt"
}

# Exit code $1 of a command whose stderr is $dir/err: empty when acceptable.
judge() {
  local rc="$1"
  if grep -q -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$dir/err"; then
    echo "sanitizer report (exit $rc)"
  elif ((rc == 137 || rc == 124)); then
    echo "no end within ${TO} s"
  elif ((rc == 2)); then
    grep -q "error:" "$dir/err" || echo "exit 2 without an error: message"
  elif ((rc != 0 && rc != 3)); then
    echo "exit $rc"
  fi
}

# The last line, also when the soak is stopped early (SIGINT, SIGTERM).
summary() {
  local s=$(($(date +%s) - t0)) n=$((i - FIRST))
  echo "soak: $n runs (seed $SEED, runs $FIRST..$((FIRST + n - 1))): solved ${count[solved]:-0}," \
    "no solution ${count[no_solution]:-0}, refused ${count[refused]:-0}," \
    "environment refused ${count[env_refused]:-0}; $failures failures; ${s} s" \
    "($(awk -v n="$n" -v s="$s" 'BEGIN { printf "%.1f", (s > 0) ? 60 * n / s : 0 }') runs/min)"
}
trap 'summary; echo "soak: stopped early" >&2; exit 1' INT TERM

for ((i = FIRST; i < FIRST + N; ++i)); do
  RANDOM=$((SEED * 100003 + i))
  dir="$OUT/run$i"
  rm -rf "$dir"
  mkdir -p "$dir"
  if ((RANDOM % 2)); then
    sys=double_integrator_2d
    planners=(fmt_pff fmt_pff_paper fmt kino_rrt_star)
  else
    sys=kinematic_car
    planners=(fmt_pff fmt_pff_paper)
  fi
  lo=$((RANDOM % 13))
  hi=$((lo + RANDOM % 9))
  boxes=(0 0.5 1)
  box=${boxes[RANDOM % 3]}
  rmin=$((3 + RANDOM % 8))   # tenths of a metre
  rmax=$((rmin + RANDOM % 11))
  robots=(0 0 0.2)
  robot=${robots[RANDOM % 3]}
  eseed=$((RANDOM * 32768 + RANDOM))
  planner=${planners[RANDOM % ${#planners[@]}]}
  samples=$((50 + RANDOM % 751))
  pseed=$((RANDOM + 1))
  refine=$( ((RANDOM % 2)) && echo true || echo false)
  gen=(timeout -s KILL "$TO" "$GEN" --system="$sys" --count=1 --seed="$eseed" --samples=30
       --planner=fmt_pff --min_obstacles="$lo" --max_obstacles="$hi" --box_probability="$box"
       --min_circle_radius="$((rmin / 10)).$((rmin % 10))"
       --max_circle_radius="$((rmax / 10)).$((rmax % 10))"
       --robot_radius="$robot" --grid=1 "${MODEL[@]}" --out="$dir/env")
  plan=()
  "${gen[@]}" >/dev/null 2>"$dir/err"
  rc=$?
  why=$(judge "$rc")
  if [[ -n "$why" ]]; then
    fail "random_envs: $why"
    continue
  fi
  if ((rc == 2)); then
    # The generator may find the drawn options too tight (a clean refusal);
    # any other refusal of the environment step is the soak's own mistake.
    grep -q "the options are too tight" "$dir/err" || { fail "random_envs: exit 2"; continue; }
    count[env_refused]=$((${count[env_refused]:-0} + 1))
    rm -rf "$dir"
    continue
  fi
  plan=(timeout -s KILL "$TO" "$PLAN" --scenario="$dir/env/scenarios/env_000.json"
        --planner="$planner" --samples="$samples" --seed="$pseed" --refine="$refine"
        "${MODEL[@]}" --out="$dir/plan")
  "${plan[@]}" >/dev/null 2>"$dir/err"
  rc=$?
  why=$(judge "$rc")
  if [[ -z "$why" && $rc -eq 0 ]] &&
     ! grep -q '"solution_check": *"ok"' "$dir/plan/result.json" 2>/dev/null; then
    why="exit 0 but result.json lacks solution_check \"ok\""
  fi
  if [[ -n "$why" ]]; then
    fail "plan: $why"
    continue
  fi
  case $rc in
    0) count[solved]=$((${count[solved]:-0} + 1)) ;;
    3) count[no_solution]=$((${count[no_solution]:-0} + 1)) ;;
    2) count[refused]=$((${count[refused]:-0} + 1)) ;;
  esac
  rm -rf "$dir"
  done_runs=$((i - FIRST + 1))
  if ((done_runs % 50 == 0)); then
    echo "soak: $done_runs/$N runs, $failures failures, $(($(date +%s) - t0)) s" >&2
  fi
done
summary
((failures == 0))
