#!/usr/bin/env bash
# gen_dataset end to end, on 12 trajectories:
#  - the file is the same for 1 and 2 workers (seed per trajectory index);
#  - a run that crashes mid-record (--debug_abort_after) and one killed
#    with SIGKILL, then --resume, both yield the uninterrupted file;
#  - shards 0/3, 1/3, 2/3 merged with merge_dataset yield it too;
#  - the last stdout line is one JSON object with written, failures, wall_s;
#  - bad flags exit 2; a flipped byte makes merge_dataset refuse the file.
set -euo pipefail
GEN="$1"
MERGE="$2"
T="${TEST_TMPDIR:-$(mktemp -d)}"
COMMON=(--system=kinematic_car --count=12 --seed=7 --progress_s=0)

"$GEN" "${COMMON[@]}" --workers=2 --out="$T/a.kpds" >"$T/a.json"
tail -n 1 "$T/a.json" | grep -q '"written":' || { echo "no JSON written"; exit 1; }
tail -n 1 "$T/a.json" | grep -q '"failures":' || { echo "no JSON failures"; exit 1; }
tail -n 1 "$T/a.json" | grep -q '"wall_s":' || { echo "no JSON wall_s"; exit 1; }
[[ ! -e "$T/a.kpds.partial" ]] || { echo "partial file left behind"; exit 1; }
cat "$T/a.json"

"$GEN" "${COMMON[@]}" --workers=1 --out="$T/b.kpds" >/dev/null
cmp "$T/a.kpds" "$T/b.kpds" || { echo "worker count changed the file"; exit 1; }

# Crash after 5 records, with half of the 6th written.
set +e
"$GEN" "${COMMON[@]}" --workers=2 --out="$T/c.kpds" --debug_abort_after=5 >/dev/null 2>&1
rc=$?
set -e
[[ $rc -ne 0 ]] || { echo "simulated crash exited 0"; exit 1; }
[[ ! -e "$T/c.kpds" && -e "$T/c.kpds.partial" ]] || { echo "unexpected files after crash"; exit 1; }
"$GEN" "${COMMON[@]}" --workers=2 --out="$T/c.kpds" --resume >"$T/c.json" 2>"$T/c.err"
grep -q "resuming" "$T/c.err" || { echo "did not resume"; cat "$T/c.err"; exit 1; }
cmp "$T/a.kpds" "$T/c.kpds" || { echo "resumed file differs"; exit 1; }

# A real SIGKILL at an arbitrary moment, then --resume.
"$GEN" "${COMMON[@]}" --workers=1 --out="$T/d.kpds" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  [[ -s "$T/d.kpds.partial" ]] && [[ $(stat -c %s "$T/d.kpds.partial") -gt 2000 ]] && break
  sleep 0.01
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
"$GEN" "${COMMON[@]}" --workers=2 --out="$T/d.kpds" --resume >/dev/null 2>&1
cmp "$T/a.kpds" "$T/d.kpds" || { echo "file resumed after SIGKILL differs"; exit 1; }

# Shards and merge.
for i in 0 1 2; do
  "$GEN" "${COMMON[@]}" --workers=2 --shard=$i/3 --out="$T/s$i.kpds" >/dev/null
done
"$MERGE" --out="$T/m.kpds" "$T/s2.kpds" "$T/s0.kpds" "$T/s1.kpds" >/dev/null
cmp "$T/a.kpds" "$T/m.kpds" || { echo "merged shards differ from the whole"; exit 1; }
set +e
"$MERGE" --out="$T/m2.kpds" "$T/s0.kpds" "$T/s2.kpds" >/dev/null 2>"$T/gap.err"
rc=$?
set -e
[[ $rc -eq 2 ]] || { echo "merge with a missing shard: rc $rc"; exit 1; }

# A flipped byte is refused, naming the file.
cp "$T/a.kpds" "$T/flip.kpds"
printf '\x55' | dd of="$T/flip.kpds" bs=1 seek=3000 conv=notrunc status=none
set +e
"$MERGE" --out="$T/m3.kpds" "$T/flip.kpds" >/dev/null 2>"$T/flip.err"
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "flip.kpds" "$T/flip.err" || { echo "flipped byte accepted"; cat "$T/flip.err"; exit 1; }

# --explain re-solves one trajectory and reports every attempt.
"$GEN" "${COMMON[@]}" --explain=3 >"$T/explain.json"
grep -q '"attempts":\[{"accepted":' "$T/explain.json" || { echo "no attempts"; cat "$T/explain.json"; exit 1; }
grep -q '"guess":"forward"' "$T/explain.json" && grep -q '"guess":"reverse"' "$T/explain.json" \
  || { echo "both guesses not reported"; exit 1; }

# Bad flags.
set +e
"$GEN" --system=unicycle --count=2 --out="$T/x.kpds" 2>/dev/null; rc1=$?
"$GEN" --count=2 --out="$T/x.kpds" --x_range=3,1 2>/dev/null; rc2=$?
"$GEN" --count=2 --out="$T/x.kpds" --shard=3/3 2>/dev/null; rc3=$?
set -e
[[ $rc1 -eq 2 && $rc2 -eq 2 && $rc3 -eq 2 ]] || { echo "bad flags: $rc1 $rc2 $rc3"; exit 1; }
echo PASS
