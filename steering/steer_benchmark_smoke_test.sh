#!/bin/sh
# Runs //steering:steer_benchmark ($1) for a moment so that it never rots:
# fails if it fails, reports nothing, or a steer edge is not 50 samples.
set -eu
out=$("$1" --benchmark_min_time=0.0001)
echo "$out"
echo "$out" | grep -q "^BM_PffCostOnly" || { echo "no benchmark ran" >&2; exit 1; }
for bm in BM_PffSteer50Samples BM_TpbvpSteer50Samples; do
  echo "$out" | grep "^$bm" | grep -q "samples=50" || { echo "$bm: not 50 samples" >&2; exit 1; }
done
