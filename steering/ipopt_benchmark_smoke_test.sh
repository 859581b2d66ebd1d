#!/usr/bin/env bash
# Runs the Ipopt benchmark once, briefly, so that it never rots.
set -euo pipefail
out=$("${TEST_SRCDIR}/${TEST_WORKSPACE}/steering/ipopt_benchmark" --benchmark_min_time=0.0001 \
      --benchmark_filter=BM_CarPffExactHessian 2>&1)
echo "$out"
grep -q "BM_CarPffExactHessian" <<<"$out"
grep -q "median_ms" <<<"$out"
