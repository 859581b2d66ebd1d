#!/usr/bin/env bash
# docs/results/ompl: kinoplan's planners against OMPL's control planners on
# the four shipped scenarios, 5 seeds, pinned to core 1. From the repository
# root:
#   docs/results/ompl/run.sh wall [OUT]   one compare run per scenario, every planner with the
#                                         same 10 s wall-clock budget per run (nice'd);
#                                         the 0.1 / 0.5 / 1 / 5 s points come from the same runs
#   docs/results/ompl/run.sh cpu [OUT]    CPU-time budgets (compare --cpu_time): per scenario
#                                         OMPL's planners at 10 CPU-s and kinoplan's at 1 CPU-s
#                                         (not nice'd: on a loaded machine a nice'd job gets too
#                                         small a share to finish)
# OUT defaults to out/ompl_results_<mode>; table.py prints the tables.
set -euo pipefail
mode=${1:?usage: run.sh wall|cpu [OUT]}
out=${2:-out/ompl_results_$mode}
bazel build //tools:compare
mkdir -p "$out"
# One compare run: scenario, directory name, planners, budget [s], the
# command it runs under (nice or env), then compare's extra flags.
compare() {
  local s=$1 dir=$2 planners=$3 limit=$4 under=$5
  shift 5
  mkdir -p "$out/$dir"
  echo "$dir: load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/load.txt"
  /usr/bin/time -f "$dir: %e s wall, %U s user, %S s sys" -a -o "$out/load.txt" \
    taskset -c 1 $under bazel-bin/tools/compare --scenario=data/scenarios/$s.json \
      --planners=$planners --seeds=5 --time_limit=$limit "$@" \
      --out="$out/$dir" --ompl_log="$out/$dir/$s.log" 2> "$out/$dir/stderr.txt"
}
for s in di_forest di_walls car_forest car_walls; do
  ours=fmt_pff,kino_rrt_star
  [[ $s == car_* ]] && ours=fmt_pff  # kino_rrt_star needs a full TPBVP
  if [[ $mode == wall ]]; then
    compare $s $s $ours,ompl_sst,ompl_rrt,ompl_kpiece 10 nice --refine
  else
    compare $s $s-ompl ompl_sst,ompl_rrt,ompl_kpiece 10 env --cpu_time
    compare $s $s-ours $ours 1 env --cpu_time --refine
    mkdir -p "$out/$s"  # one compare.csv per scenario for table.py
    { cat "$out/$s-ours/compare.csv"; tail -n +2 "$out/$s-ompl/compare.csv"; } > "$out/$s/compare.csv"
  fi
done
echo "end: load $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/load.txt"
python3 docs/results/ompl/table.py "$out" $([[ $mode == cpu ]] && echo 1) | tee "$out/table.md"
