#!/usr/bin/env bash
# usage: plan_check.sh PLAN_BINARY OUT.txt (cwd = a checkout): the team's baseline script (every planner, 2 sample counts, 2 radii, 3 seeds) with fmt_pff_paper added and
# the refinement's time_s dropped from the hash as well (run.sh's hash keeps it, so two runs of one binary differ)
set -u
bin=$1; outf=$2; : > "$outf"
tmp=$(mktemp -d)
for sc in di_forest di_walls car_forest car_walls; do
  case $sc in di_*) planners="fmt_pff fmt_pff_paper fmt kino_rrt_star";; *) planners="fmt_pff fmt_pff_paper";; esac
  for pl in $planners; do
    for n in 300 1000; do
      for r in 0 4; do
        for seed in 1 2 3; do
          $bin --scenario=data/scenarios/$sc.json --planner=$pl --samples=$n --seed=$seed --radius=$r --out=$tmp/o >/dev/null 2>&1
          rc=$?
          h=$(python3 -c "
import json,sys,hashlib
j=json.load(open('$tmp/o/result.json'))
for k in ['planning_time_s','timing']: j.pop(k,None)
if j.get('refinement'): j['refinement'].pop('time_s',None)
print('%r'%j.get('cost'), j['tree_size'], hashlib.sha1(json.dumps(j,sort_keys=True).encode()).hexdigest()[:12])" 2>/dev/null || echo NA)
          echo "$sc $pl n=$n r=$r seed=$seed rc=$rc $h" >> "$outf"
        done
      done
    done
  done
done
rm -rf $tmp
