#!/usr/bin/env bash
# Kill safety (issue 10, item 5): SIGKILL at seeded random moments of one
# tool never leaves a partial file under an output's final name.
#
#   kill_safety_test.sh TOOL BIN [INPUTS...] (TOOL: plan, compare, train,
#   gen_dataset or random_envs; see the case below for INPUTS)
#
#  - one uninterrupted run gives the reference outputs and the run time T;
#  - then K runs, each killed with SIGKILL (the tool, then the worker
#    processes it forked) after a delay drawn from a seeded generator in
#    [0, 1.2 T] (RANDOM=$SEED, so the list of fractions of T is fixed; it is
#    printed). Odd runs start in an empty directory, even runs in one holding
#    complete outputs of a different run (the old files must survive whole
#    or be replaced whole);
#  - after each kill every file in the output directory is either a
#    temporary (NAME.tmp.<pid> of base/atomic_file.h, NAME.partial of
#    learning/dataset.h) or a complete output: JSON parses, SVG parses as
#    XML with an <svg> root, CSV has the reference's header, a trailing
#    newline and the header's field count on every line, .kpds / .kpnn
#    (deterministic for the flags) are byte-equal to the new or the old
#    reference; anything else fails the test;
#  - a last uninterrupted run in the directory of the last kill (temporaries
#    and all) succeeds and gives the reference's deterministic files: a
#    leftover temporary is never taken for an input or an output.
set -euo pipefail
TOOL="$1"
BIN="$2"
shift 2
T="${TEST_TMPDIR:-$(mktemp -d)}/kill_$TOOL"
rm -rf "$T"
mkdir -p "$T"
SEED="${KILL_SEED:-10}"
KILLS="${KILLS:-8}"

# NEW: the command whose outputs are checked; OLD: the same tool with other
# flags (a different set of complete outputs); OUT: how a command names its
# output (a directory, or for gen_dataset a file in the directory).
case "$TOOL" in
  plan)  # INPUTS: a double-integrator scenario
    NEW=("$BIN" --scenario="$1" --planner=fmt_pff --samples=1500 --seed=3)
    OLD=("$BIN" --scenario="$1" --planner=fmt_pff --samples=300 --seed=4)
    out_flag() { echo "--out=$1"; }
    ;;
  compare)  # INPUTS: a double-integrator scenario
    NEW=("$BIN" --scenario="$1" --seeds=2 --samples_list=150,300 --time_limit=0.2)
    OLD=("$BIN" --scenario="$1" --seeds=1 --samples_list=100 --time_limit=0.1)
    out_flag() { echo "--out=$1"; }
    ;;
  random_envs)  # INPUTS: none
    NEW=("$BIN" --system=double_integrator_2d --count=6 --samples=400 --seed=2 --grid=2)
    OLD=("$BIN" --system=double_integrator_2d --count=2 --samples=100 --seed=3 --grid=1)
    out_flag() { echo "--out=$1"; }
    ;;
  train)  # INPUTS: //tools:gen_dataset (makes the data set)
    "$1" --system=kinematic_car --count=12 --seed=3 --progress_s=0 --workers=1 \
      --out="$T/d.kpds" >/dev/null 2>&1
    COMMON=(--dataset="$T/d.kpds" --controller_hidden=16,16 --cost_hidden=16 --patience=1000 --threads=1)
    NEW=("$BIN" "${COMMON[@]}" --epochs=150 --seed=5)
    OLD=("$BIN" "${COMMON[@]}" --epochs=2 --seed=6)
    out_flag() { echo "--out=$1"; }
    ;;
  gen_dataset)  # INPUTS: none
    NEW=("$BIN" --system=kinematic_car --count=8 --seed=7 --progress_s=0 --workers=2)
    OLD=("$BIN" --system=kinematic_car --count=2 --seed=8 --progress_s=0 --workers=1)
    out_flag() { echo "--out=$1/set.kpds"; }
    ;;
  *)
    echo "unknown tool $TOOL"
    exit 1
    ;;
esac

now_ms() { date +%s%3N; }

mkdir -p "$T/ref" "$T/old"
t0=$(now_ms)
"${NEW[@]}" "$(out_flag "$T/ref")" >"$T/ref.log" 2>&1 || { echo "reference run failed"; cat "$T/ref.log"; exit 1; }
ms=$(($(now_ms) - t0))
"${OLD[@]}" "$(out_flag "$T/old")" >"$T/old.log" 2>&1 || { echo "old run failed"; cat "$T/old.log"; exit 1; }
(cd "$T/ref" && find . -type f | sort) >"$T/ref.files"
[[ -s "$T/ref.files" ]] || { echo "the reference run wrote nothing"; exit 1; }
echo "$TOOL: reference run ${ms} ms, outputs: $(tr '\n' ' ' <"$T/ref.files")"

# Every file of DIR is a temporary or a complete output (see the top).
# (/usr/bin/python3 first: a pyenv shim on PATH costs seconds per call.)
PY="$(command -v /usr/bin/python3 || command -v python3)"
check_dir() {
  "$PY" - "$1" "$T/ref" "$T/old" <<'EOF'
import json, os, re, sys, xml.etree.ElementTree as ET
d, ref, old = sys.argv[1:4]
bad, temps, outs = [], 0, 0
for root, _, files in os.walk(d):
    for f in files:
        p = os.path.join(root, f)
        rel = os.path.relpath(p, d)
        if re.search(r'\.tmp\.\d+$', f) or f.endswith('.partial'):
            temps += 1
            continue
        refs = [os.path.join(r, rel) for r in (ref, old) if os.path.exists(os.path.join(r, rel))]
        if not refs:
            bad.append(rel + ": not an output of this tool")
            continue
        outs += 1
        data = open(p, 'rb').read()
        try:
            if f.endswith('.json'):
                json.loads(data)
            elif f.endswith('.svg'):
                if not ET.fromstring(data).tag.endswith('svg'):
                    raise ValueError('root is not <svg>')
            elif f.endswith('.csv'):
                text = data.decode()
                if not text.endswith('\n'):
                    raise ValueError('no trailing newline')
                lines = text.split('\n')[:-1]
                headers = [open(r).readline().rstrip('\n') for r in refs]
                if lines[0] not in headers:
                    raise ValueError('header %r' % lines[0])
                n = lines[0].count(',')
                for i, l in enumerate(lines):
                    if l.count(',') != n:
                        raise ValueError('line %d has %d fields, header %d' % (i + 1, l.count(',') + 1, n + 1))
            elif f.endswith('.kpds') or f.endswith('.kpnn'):
                if all(open(r, 'rb').read() != data for r in refs):
                    raise ValueError('differs from the new and the old complete file')
            else:
                raise ValueError('no rule for this kind of file')
        except Exception as e:
            bad.append('%s: %s (%d bytes)' % (rel, e, len(data)))
for b in bad:
    print('INCOMPLETE OUTPUT', b)
print('%d outputs, %d temporaries' % (outs, temps))
sys.exit(1 if bad else 0)
EOF
}
check_dir "$T/ref" >/dev/null || { echo "the reference outputs fail the check"; check_dir "$T/ref"; exit 1; }

RANDOM=$SEED
for k in $(seq 1 "$KILLS"); do
  frac=$((RANDOM % 1200))
  delay=$(printf '%d.%03d' $((ms * frac / 1000000)) $(((ms * frac / 1000) % 1000)))
  dir="$T/k$k"
  mkdir -p "$dir"
  ((k % 2 == 0)) && cp -r "$T/old/." "$dir/"
  "${NEW[@]}" "$(out_flag "$dir")" >"$dir.log" 2>&1 &
  pid=$!
  sleep "$delay"
  children=$(pgrep -P "$pid" || true)
  kill -9 "$pid" 2>/dev/null && how=killed || how="had finished"
  [[ -z "$children" ]] || kill -9 $children 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  printf 'kill %d at %s s (%d.%d%% of T, %s): ' "$k" "$delay" $((frac / 10)) $((frac % 10)) "$how"
  check_dir "$dir" || { echo "after kill $k:"; ls -la "$dir"; exit 1; }
done

# The last killed directory, temporaries and all, then a whole run.
dir="$T/k$KILLS"
"${NEW[@]}" "$(out_flag "$dir")" >"$dir.final.log" 2>&1 || { echo "run after the kills failed"; cat "$dir.final.log"; exit 1; }
check_dir "$dir"
while read -r f; do
  [[ -f "$dir/$f" ]] || { echo "run after the kills lacks $f"; exit 1; }
  case "$f" in
    *.kpds|*.kpnn) cmp "$T/ref/$f" "$dir/$f" || { echo "$f differs from the reference"; exit 1; } ;;
  esac
done <"$T/ref.files"
echo PASS
