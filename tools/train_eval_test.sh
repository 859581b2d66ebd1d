#!/usr/bin/env bash
# train and eval_controller end to end on a tiny data set (30 trajectories):
#  - train writes both model files and ends with one JSON line; same seed,
#    same files, byte for byte (training is deterministic);
#  - eval_controller's last line is one JSON object with the keys;
#  - bad input exits 2 with a message (missing data set, corrupted model).
set -euo pipefail
GEN="$1"
TRAIN="$2"
EVAL="$3"
T="${TEST_TMPDIR:-$(mktemp -d)}"

"$GEN" --system=kinematic_car --count=30 --seed=3 --progress_s=0 --out="$T/d.kpds" >/dev/null 2>&1
ARGS=(--dataset="$T/d.kpds" --epochs=3 --controller_hidden=16,16 --cost_hidden=16 --seed=5)
"$TRAIN" "${ARGS[@]}" --out="$T/m1" >"$T/train1.txt" 2>"$T/train1.err"
"$TRAIN" "${ARGS[@]}" --out="$T/m2" --threads=1 >/dev/null 2>&1
# People's text (progress) on stderr, the one JSON summary line on stdout.
grep -q "^\[controller\] epoch 3/3 .*val .*ETA" "$T/train1.err" || { echo "no progress line on stderr"; cat "$T/train1.err"; exit 1; }
[[ $(wc -l <"$T/train1.txt") -eq 1 ]] || { echo "train stdout is not one line"; cat "$T/train1.txt"; exit 1; }
grep -q '^{.*"cost_to_go":' "$T/train1.txt" || { echo "no JSON summary"; exit 1; }
for f in controller.kpnn cost_to_go.kpnn; do
  [[ -s "$T/m1/$f" ]] || { echo "missing $f"; exit 1; }
  cmp "$T/m1/$f" "$T/m2/$f" || { echo "$f differs between runs with the same seed"; exit 1; }
done

"$EVAL" --model_dir="$T/m1" --count=20 --cost_count=2 --seed=1 >"$T/eval.txt" 2>"$T/eval.err"
[[ $(wc -l <"$T/eval.txt") -eq 1 ]] || { echo "eval stdout is not one line"; cat "$T/eval.txt"; exit 1; }
grep -q "^within 0.30 of the goal" "$T/eval.err" || { echo "no people's lines on stderr"; cat "$T/eval.err"; exit 1; }
last=$(tail -n 1 "$T/eval.txt")
for key in within_tolerance_fraction median_final_error p95_final_error median_cost_ratio \
    median_cost_to_go_ratio; do
  echo "$last" | grep -q "\"$key\":" || { echo "eval JSON lacks $key: $last"; exit 1; }
done

set +e
"$TRAIN" --dataset="$T/nope.kpds" --out="$T/m3" >/dev/null 2>"$T/err1"
rc1=$?
printf 'X' | dd of="$T/m1/controller.kpnn" bs=1 seek=100 conv=notrunc 2>/dev/null
"$EVAL" --model_dir="$T/m1" --count=5 >/dev/null 2>"$T/err2"
rc2=$?
# The old spellings are refused with a hint naming the new one.
"$EVAL" --model="$T/m1" >/dev/null 2>"$T/err3"
rc3=$?
"$TRAIN" "${ARGS[@]}" --out="$T/m4" --time_limit_s=5 >/dev/null 2>"$T/err4"
rc4=$?
set -e
[[ $rc1 -eq 2 ]] || { echo "missing data set: exit $rc1"; exit 1; }
[[ $rc2 -eq 2 ]] || { echo "corrupted model: exit $rc2"; exit 1; }
[[ $rc3 -eq 2 ]] && grep -q -- "--model_dir" "$T/err3" || { echo "--model: exit $rc3"; cat "$T/err3"; exit 1; }
[[ $rc4 -eq 2 ]] && grep -q -- "--time_limit " "$T/err4" || { echo "--time_limit_s: exit $rc4"; cat "$T/err4"; exit 1; }
grep -q "nope.kpds" "$T/err1" || { echo "message does not name the file"; cat "$T/err1"; exit 1; }
grep -q "controller.kpnn.*checksum" "$T/err2" || { echo "bad message"; cat "$T/err2"; exit 1; }
echo PASS
