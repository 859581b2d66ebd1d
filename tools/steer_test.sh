#!/usr/bin/env bash
# Exit codes and output of //tools:steer. Usage: steer_test.sh path/to/steer
set -u
STEER="$1"
fails=0
# Per-test scratch (Bazel's TEST_TMPDIR; /tmp is shared with other tests).
TMP="${TEST_TMPDIR:-$(mktemp -d)}"
ERR="$TMP/steer_stderr"
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# run ARGS...: sets $out, $err, $code.
run() {
  out="$("$STEER" "$@" 2>"$ERR")"
  code=$?
  err="$(cat "$ERR")"
}

# field NAME: the number after "NAME": in $out.
field() { printf '%s' "$out" | sed -n "s/.*\"$1\":\([^,}]*\).*/\1/p"; }
# final_state components, space separated.
final_state() { printf '%s' "$out" | sed -n 's/.*"final_state":\[\([^]]*\)\].*/\1/p' | tr ',' ' '; }
# near A B TOL: |A - B| <= TOL * (1 + |B|).
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; exit !(d <= t * (1 + m)) }'; }

expect_ok() {  # DESCRIPTION COST TF FINAL_STATE(space separated) -- ARGS...
  local desc="$1" cost="$2" tf="$3" fs="$4"
  shift 5
  run "$@"
  [ "$code" -eq 0 ] || { fail "$desc: exit $code ($err)"; return; }
  [ -z "$err" ] || fail "$desc: stderr not empty: $err"
  [ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] || fail "$desc: not exactly one line: $out"
  printf '%s' "$out" | grep -Eq '^\{"cost":[^,]+,"tf":[^,]+,"final_state":\[[^]]*\]\}$' ||
    fail "$desc: not the expected JSON shape: $out"
  near "$(field cost)" "$cost" 1e-12 || fail "$desc: cost $(field cost), want $cost"
  near "$(field tf)" "$tf" 1e-12 || fail "$desc: tf $(field tf), want $tf"
  set -- $(final_state)
  local want=($fs)
  [ "$#" -eq 4 ] || { fail "$desc: final_state has $# entries: $out"; return; }
  for i in 0 1 2 3; do
    near "$1" "${want[$i]}" 1e-12 || fail "$desc: final_state[$i] = $1, want ${want[$i]}"
    shift
  done
}

expect_bad() {  # DESCRIPTION -- ARGS...
  local desc="$1"
  shift 2
  run "$@"
  [ "$code" -eq 2 ] || fail "$desc: exit $code, want 2 (stdout: $out)"
  [ -n "$err" ] || fail "$desc: no message on stderr"
  [ -z "$out" ] || fail "$desc: stdout not empty: $out"
}

DI=--system=double_integrator_2d
# Rest to rest over a = 1 (w = r = 1): J(T) = T + 12/T^3, T* = sqrt(6),
# J* = 8/sqrt(6).
expect_ok "full rest-to-rest" 3.2659863237109041 2.4494897427831779 "1 0 0 0" -- \
  $DI --mode=full --from=0,0,0,0 --to=1,0,0,0
# The same along y, with w = 4 and R = 4 I: J*(w, R) = w J*(1, R / w).
expect_ok "full weighted" 13.063945294843616 2.4494897427831779 "0 1 0 0" -- \
  $DI --mode=full --from=0,0,0,0 --to=0,1,0,0 --control_weight=4,4 --time_weight=4
# PFF from rest over a = 2: J(T) = T + 12/T^3 again, v(T) = 1.5 a / T.
expect_ok "pff from rest" 3.2659863237109041 2.4494897427831779 "2 0 1.2247448713915889 0" -- \
  $DI --mode=pff --from=0,0,0,0 --to=2,0
# Space-separated flag values work too.
expect_ok "pff space-separated" 3.2659863237109041 2.4494897427831779 "2 0 1.2247448713915889 0" -- \
  --system double_integrator_2d --mode pff --from 0,0,0,0 --to 2,0
# Already there.
expect_ok "full from == to" 0 0 "1 2 3 4" -- $DI --mode=full --from=1,2,3,4 --to=1,2,3,4
expect_ok "pff same position" 0 0 "1 2 3 4" -- $DI --mode=pff --from=1,2,3,4 --to=1,2

# PFF is never above the full TPBVP to the same position.
run $DI --mode=pff --from=0,0,1,0 --to=3,4
pff_cost="$(field cost)"
run $DI --mode=full --from=0,0,1,0 --to=3,4,0,0
full_cost="$(field cost)"
awk -v p="$pff_cost" -v f="$full_cost" 'BEGIN { exit !(p > 0 && p < f) }' ||
  fail "pff cost $pff_cost not below full cost $full_cost"

expect_bad "unknown system" -- --system=kinematic_car --mode=full --from=0,0,0,0 --to=1,0,0,0
expect_bad "no system" -- --mode=full --from=0,0,0,0 --to=1,0,0,0
expect_bad "unknown mode" -- $DI --mode=partial --from=0,0,0,0 --to=1,0
expect_bad "from count" -- $DI --mode=full --from=0,0,0 --to=1,0,0,0
expect_bad "missing from" -- $DI --mode=full --to=1,0,0,0
expect_bad "full to count" -- $DI --mode=full --from=0,0,0,0 --to=1,0
expect_bad "pff to count" -- $DI --mode=pff --from=0,0,0,0 --to=1,0,0,0
expect_bad "not a number" -- $DI --mode=full --from=a,0,0,0 --to=1,0,0,0
expect_bad "empty component" -- $DI --mode=full --from=0,,0,0 --to=1,0,0,0
expect_bad "NaN" -- $DI --mode=full --from=nan,0,0,0 --to=1,0,0,0
expect_bad "inf" -- $DI --mode=pff --from=0,0,0,0 --to=inf,0
expect_bad "zero control weight" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 --control_weight=0,1
expect_bad "negative control weight" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 --control_weight=1,-1
expect_bad "control weight count" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 --control_weight=1
expect_bad "zero time weight" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 --time_weight=0
expect_bad "negative time weight" -- $DI --mode=pff --from=0,0,0,0 --to=1,0 --time_weight=-1
expect_bad "time weight not a number" -- $DI --mode=pff --from=0,0,0,0 --to=1,0 --time_weight=fast
expect_bad "unknown flag" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 --speed=3
expect_bad "positional argument" -- $DI --mode=full --from=0,0,0,0 --to=1,0,0,0 extra

if [ "$fails" -ne 0 ]; then
  echo "$fails failure(s)" >&2
  exit 1
fi
echo "PASS"
