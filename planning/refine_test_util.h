// Test-only: a stored plan (planning/testdata/plans/*.json) with the
// problem it solves, for the refinement's tests and benchmark.
//
//   std::unique_ptr<StoredPlan> p =
//       LoadStoredPlan("planning/testdata/plans/car_forest_fmt_pff_1000_seed1.json");
//   absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan);
//
// The files are kinoplan.plan/1: {"scenario": "<runfiles path>", "planner",
// "samples", "seed", "cost", "solution": {"t", "x", "u"}}, the `solution`
// and `cost` of the plan tool's result.json. Regenerated with
//   bazel build //tools:plan && planning/testdata/plans/regenerate.sh
// The problem has no steering (refinement does not use one); the system's
// bounds come from the scenario's limits (planning/scenario_limits.h).
#ifndef KINOPLAN_PLANNING_REFINE_TEST_UTIL_H_
#define KINOPLAN_PLANNING_REFINE_TEST_UTIL_H_

#include <memory>
#include <string>

#include "collision/collision_checker.h"
#include "collision/scenario.h"
#include "dynamics/system.h"
#include "dynamics/trajectory.h"
#include "planning/problem.h"

namespace kinoplan {

struct StoredPlan {
  std::string name;  // the scenario's name
  Scenario scenario;
  std::unique_ptr<System> system;
  std::unique_ptr<CollisionChecker> exact;  // margin 0, for CheckSolution
  PlanningProblem problem;                  // system, cost, start, goal (no steering)
  Trajectory plan;
  double cost = 0.0;                        // as stored
  StoredPlan() = default;
  StoredPlan(const StoredPlan&) = delete;
  StoredPlan& operator=(const StoredPlan&) = delete;
};

// Aborts on a bad file (tests only). `path` is relative to the runfiles root.
std::unique_ptr<StoredPlan> LoadStoredPlan(const std::string& path);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_REFINE_TEST_UTIL_H_
