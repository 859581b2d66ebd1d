// Test-only expectations shared by the planner tests (gtest).
//
//   const PlannerResult a = planner->Solve(problem, {}), b = again->Solve(problem, {});
//   ExpectSamePlan(a, b);   // the same seed gives the same plan, bit for bit
#ifndef KINOPLAN_PLANNING_PLANNER_TESTING_H_
#define KINOPLAN_PLANNING_PLANNER_TESTING_H_

#include "planning/planner.h"

namespace kinoplan {

// Same status and cost (==, not near), same tree (every node's state and
// parent) and the same solution (times and states).
void ExpectSamePlan(const PlannerResult& a, const PlannerResult& b);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_PLANNER_TESTING_H_
