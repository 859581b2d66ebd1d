#!/usr/bin/env bash
# Runs the refinement benchmark once, briefly, so that it never rots.
set -euo pipefail
out=$("$1" --benchmark_min_time=0.0001 --benchmark_filter='BM_Refine/di_walls' 2>&1)
echo "$out"
grep -q "BM_Refine/di_walls" <<<"$out"
grep -q "cost_after" <<<"$out"
