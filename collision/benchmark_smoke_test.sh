#!/bin/sh
# Runs a google-benchmark binary ($1) very briefly; fails if it fails or
# reports nothing.
set -eu
out=$("$1" --benchmark_min_time=0.0001)
echo "$out"
echo "$out" | grep -q "^BM_" || { echo "no benchmark ran" >&2; exit 1; }
