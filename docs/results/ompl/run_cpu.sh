#!/usr/bin/env bash
# docs/results/ompl, CPU-time budgets (compare --cpu_time): the SST
# table was measured in CPU seconds; on a shared, loaded machine a wall-clock
# budget buys an unknown, varying share of a core. Per shipped scenario, one
# compare run of OMPL's planners at 10 CPU-s and one of kinoplan's at 1 CPU-s
# (their 0.1 / 0.5 / 1 s points; 10 s for them is in the wall-clock run.sh),
# 5 seeds, pinned to core 1. From the repository root:
#   docs/results/ompl/run_cpu.sh [OUT]     (default out/ompl_results_cpu)
set -euo pipefail
out=${1:-out/ompl_results_cpu}
bazel build //tools:compare
mkdir -p "$out"
for s in di_forest di_walls car_forest car_walls; do
  case $s in
    di_*) ours=fmt_pff,kino_rrt_star ;;
    *) ours=fmt_pff ;;
  esac
  for part in ompl ours; do
    if [[ $part == ompl ]]; then planners=ompl_sst,ompl_rrt,ompl_kpiece limit=10 refine=--refine=false
    else planners=$ours limit=1 refine=--refine; fi
    mkdir -p "$out/$s-$part"
    echo "$s $part: load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/load.txt"
    /usr/bin/time -f "$s $part: %e s wall, %U s user, %S s sys" -a -o "$out/load.txt" \
      taskset -c 1 bazel-bin/tools/compare --scenario=data/scenarios/$s.json --cpu_time \
        --planners=$planners --seeds=5 --time_limit=$limit $refine \
        --out="$out/$s-$part" --ompl_log="$out/$s-$part/$s.log" 2> "$out/$s-$part/stderr.txt"
  done
  # one compare.csv per scenario for table.py
  mkdir -p "$out/$s"
  { cat "$out/$s-ours/compare.csv"; tail -n +2 "$out/$s-ompl/compare.csv"; } > "$out/$s/compare.csv"
done
echo "end: load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/load.txt"
python3 docs/results/ompl/table.py "$out" | tee "$out/table.md"
