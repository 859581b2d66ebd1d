#!/usr/bin/env bash
# usage: paper_check.sh PLAN_BINARY OUT.txt; fmt_pff_paper: cost, tree size, result.json hash minus timings; 4 scenarios x n 300/1000 x r 0/4 x seeds 1-3
bin=$1; outf=$2; : > "$outf"; tmp=$(mktemp -d)
# run from the worktree root
for sc in di_forest di_walls car_forest car_walls; do for n in 300 1000; do for r in 0 4; do for seed in 1 2 3; do
  $bin --scenario=data/scenarios/$sc.json --planner=fmt_pff_paper --samples=$n --seed=$seed --radius=$r --out=$tmp/o >/dev/null 2>&1; rc=$?
  h=$(python3 -c "
import json,hashlib
j=json.load(open('$tmp/o/result.json'))
for k in ['planning_time_s','timing']: j.pop(k,None)
if j.get('refinement'): j['refinement'].pop('time_s',None)
print('%r'%j.get('cost'), j['tree_size'], hashlib.sha1(json.dumps(j,sort_keys=True).encode()).hexdigest()[:12])" 2>/dev/null || echo NA)
  echo "$sc fmt_pff_paper n=$n r=$r seed=$seed rc=$rc $h" >> "$outf"
done; done; done; done; rm -rf $tmp
