#!/usr/bin/env bash
# docs/results/ompl: kinoplan's planners against OMPL's control planners,
# one compare run per shipped scenario (5 seeds, 10 s wall-clock budget per
# anytime run; the 0.1 / 0.5 / 1 / 5 s points come from the same runs'
# anytime logs), pinned to one core. From the repository root:
#   docs/results/ompl/run.sh [OUT]     (default out/ompl_results)
set -euo pipefail
out=${1:-out/ompl_results}
bazel build //tools:compare
mkdir -p "$out"
for s in di_forest di_walls car_forest car_walls; do
  case $s in
    di_*) planners=fmt_pff,kino_rrt_star,ompl_sst,ompl_rrt,ompl_kpiece ;;
    *) planners=fmt_pff,ompl_sst,ompl_rrt,ompl_kpiece ;;  # kino_rrt_star needs a full TPBVP
  esac
  mkdir -p "$out/$s"
  echo "$s: load $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$out/load.txt"
  /usr/bin/time -f "$s: %e s wall, %U s user, %S s sys" -a -o "$out/load.txt" \
    taskset -c 1 nice bazel-bin/tools/compare --scenario=data/scenarios/$s.json \
      --planners=$planners --seeds=5 --time_limit=10 --refine \
      --out="$out/$s" --ompl_log="$out/$s/$s.log" 2> "$out/$s/stderr.txt"
done
echo "end: load $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$out/load.txt"
python3 docs/results/ompl/table.py "$out" | tee "$out/table.md"
