#!/bin/sh
# Runs a benchmark binary for a token time so that it never rots.
set -e
"$1" --benchmark_min_time=0.0001 --benchmark_filter='.*' >/dev/null
