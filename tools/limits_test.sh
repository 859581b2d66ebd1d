#!/usr/bin/env bash
# Resource limits as clear errors (issue 10; README "Reliability"): every case
# exits 2 at once with a message naming the flag or field and the limit.
#   limits_test.sh PLAN COMPARE DI_FOREST
set -euo pipefail
PLAN=$1 COMPARE=$2 FOREST=$3
T="${TEST_TMPDIR:-$(mktemp -d)}"
fail() { echo "FAIL: $*" >&2; exit 1; }
# expect_refusal MESSAGE command...: exit 2 within 30 s, MESSAGE on stderr.
expect_refusal() {
  local want=$1; shift
  set +e; timeout 30 "$@" >"$T/stdout" 2>"$T/stderr"; local rc=$?; set -e
  [[ $rc == 2 ]] || { cat "$T/stderr" >&2; fail "rc $rc, want 2: $*"; }
  grep -qF -- "$want" "$T/stderr" || fail "stderr lacks '$want': $(cat "$T/stderr")"
  [[ ! -e "$T/out/result.json" ]] || fail "a refused run wrote result.json: $*"
}
PLANS=("$PLAN" --planner=fmt_pff --out="$T/out")

# A sample count beyond the memory budget (was: ran towards ~1.6 TB).
expect_refusal "plan: error: --samples: 100000000 would need about 2457.6 GB, more than the 4 GiB memory budget of a run at ~24 KB per sample" \
  "${PLANS[@]}" --scenario="$FOREST" --samples=100000000
expect_refusal "at most 160000" "${PLANS[@]}" --scenario="$FOREST" --samples=160001
expect_refusal "--samples_list: '1000000': must be <= 160000 (the 4 GiB memory budget" \
  "$COMPARE" --scenario="$FOREST" --samples_list=250,1000000 --out="$T/cmp"
expect_refusal "--rrt_iterations: 10000000 would need about" \
  "$COMPARE" --scenario="$FOREST" --rrt_iterations=10000000 --out="$T/cmp"

# Paths: a directory, a missing file, each its own message (was: "malformed JSON").
expect_refusal "plan: error: $T: is a directory, not a file" "${PLANS[@]}" --scenario="$T"
expect_refusal "plan: error: $T/missing.json: cannot open: No such file or directory" \
  "${PLANS[@]}" --scenario="$T/missing.json"
# (An unreadable file: base/atomic_file_test; this test may run as root.)

# Scenarios beyond the caps: workspace side, coordinates, obstacle count, file size.
python3 - "$FOREST" "$T" <<'PY'
import json, sys
base, t = sys.argv[1], sys.argv[2]
j = json.load(open(base))
def write(name, k):
    json.dump(k, open(f"{t}/{name}", "w"), separators=(",", ":"))
w = json.loads(json.dumps(j)); w["workspace"] = {"min": [0, 0], "max": [1e7, 1e7]}
write("wide.json", w)
f = json.loads(json.dumps(j)); f["workspace"] = {"min": [0, 2e6], "max": [20, 2e6 + 20]}
write("far.json", f)
# 240,000 points in [5, 15]^2 (clear of start and goal), compact: ~11 MB.
m = json.loads(json.dumps(j))
m["obstacles"] = [{"circle": {"center": [5 + (i % 600) / 60, 5 + (i // 600) / 40], "radius": 0}}
                  for i in range(240000)]
write("many.json", m)
# 100,000 obstacles, the cap itself: loads (and plans).
m["obstacles"] = m["obstacles"][:100000]
write("cap.json", m)
# A valid scenario padded past 16 MiB.
open(f"{t}/big.json", "w").write(json.dumps(j) + " " * (16 << 20))
PY
expect_refusal "wide.json: workspace.max[0]: the workspace spans 1e+07 m along axis 0, more than the 10000 m limit on a workspace side" \
  "${PLANS[@]}" --scenario="$T/wide.json"
expect_refusal "far.json: workspace.min[1]: must be within +-1e+06 m (the limit on workspace coordinates), got 2e+06" \
  "${PLANS[@]}" --scenario="$T/far.json"
[[ $(stat -c %s "$T/many.json") -lt $((16 << 20)) ]] || fail "many.json is over the size cap"
expect_refusal "many.json: obstacles: 240000 obstacles, more than the limit of 100000" \
  "${PLANS[@]}" --scenario="$T/many.json"
expect_refusal "big.json: $(stat -c %s "$T/big.json") bytes, more than the 16777216-byte limit of a scenario file" \
  "${PLANS[@]}" --scenario="$T/big.json"
set +e; timeout 60 "$PLAN" --planner=fmt_pff --samples=300 --refine=false --scenario="$T/cap.json" \
  --out="$T/cap" >/dev/null 2>"$T/stderr"; rc=$?; set -e
[[ $rc == 0 || $rc == 3 ]] || { cat "$T/stderr" >&2; fail "100,000 obstacles: rc $rc, want 0 or 3"; }
echo PASS
