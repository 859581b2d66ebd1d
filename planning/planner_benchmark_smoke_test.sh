#!/usr/bin/env bash
# Runs the planner benchmark once, briefly, so that it never rots.
set -euo pipefail
out="$("$1" --benchmark_min_time=0.0001 --benchmark_filter='/500$|BM_Car' 2>&1)"
echo "$out"
for b in BM_FmtPff/500 BM_FmtPffPaper/500 BM_Fmt/500 BM_KinoRrtStar/500 \
    BM_Car/fmt_pff_paper/1000 BM_Car/fmt_pff/1000; do
  grep -q "$b" <<<"$out" || { echo "missing $b" >&2; exit 1; }
done
