// The main() of //tools:plan and of the thin //tools:fmt_pff, //tools:fmt_star
// and //tools:kino_rrt_star (the same flags; those fix --planner).
//
//   plan --scenario=FILE --planner=NAME --samples=N --seed=S
//        [--radius=R] [--time_limit=S] [--model_dir=DIR] --out=DIR
//
// NAME: a planner of planning/planner_registry.h (fmt_pff, ...).
// Writes DIR/result.json (tools/plan_lib.h) and DIR/plan.svg atomically and
// prints one summary line on stderr (nothing on stdout: tools/cli.h's
// streams rule); a radius capped by problem.max_radius (a learned
// steering's training range) or --max_radius is announced on stderr and in
// result.json's "radius_capped". Every solution goes through the independent
// CheckSolution; a failed check is a bug and exits 1.
// Exit codes (tools/cli.h, InitTool): 0 solved, 2 bad input (unknown flag or
// planner, bad number, missing --scenario/--out/--planner, unreadable or
// invalid scenario, planner refuses the problem), 3 no solution found
// (no_solution or timed_out; result.json is still written).
#ifndef KINOPLAN_TOOLS_PLAN_MAIN_H_
#define KINOPLAN_TOOLS_PLAN_MAIN_H_

#include <string>

namespace kinoplan {

// `fixed_planner` empty: --planner chooses; else the planner is fixed and
// --planner, if given, must agree.
int PlanMain(int argc, char** argv, const std::string& fixed_planner);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_PLAN_MAIN_H_
