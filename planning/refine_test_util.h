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
// The problem is the one planning/setup.h builds (the car with the shipped
// models), as the tools plan it.
#ifndef KINOPLAN_PLANNING_REFINE_TEST_UTIL_H_
#define KINOPLAN_PLANNING_REFINE_TEST_UTIL_H_

#include <memory>
#include <string>

#include "collision/collision_checker.h"
#include "collision/scenario.h"
#include "dynamics/system.h"
#include "dynamics/trajectory.h"
#include "planning/problem.h"
#include "planning/setup.h"

namespace kinoplan {

struct StoredPlan {
  std::string name;  // the scenario's name
  Scenario scenario;
  std::unique_ptr<PlanningSetup> setup;     // what the tools build (planning/setup.h)
  const System* system = nullptr;           // setup's
  const CollisionChecker* exact = nullptr;  // setup's, margin 0, for CheckSolution
  PlanningProblem problem;                  // setup's problem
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
