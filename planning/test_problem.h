// Test-only: a double-integrator PlanningProblem built from a scenario file
// (the tools build theirs with tools/problem_factory.h, which planning/ must
// not depend on; both take the bounds from planning/scenario_limits.h).
//
//   std::unique_ptr<TestProblem> p = LoadTestProblem("data/scenarios/di_forest.json");
//   PlannerResult r = FmtStar(FmtStarOptions::Pff()).Solve(p->problem, {});
//   EXPECT_OK(CheckSolution(p->problem, *p->exact, r.solution, r.cost));
#ifndef KINOPLAN_PLANNING_TEST_PROBLEM_H_
#define KINOPLAN_PLANNING_TEST_PROBLEM_H_

#include <memory>
#include <string>

#include "collision/collision_checker.h"
#include "collision/scenario.h"
#include "dynamics/double_integrator.h"
#include "planning/problem.h"
#include "steering/steering.h"

namespace kinoplan {

struct TestProblem {
  Scenario scenario;
  std::unique_ptr<DoubleIntegrator2D> system;
  std::unique_ptr<Steering> steering;
  std::unique_ptr<CollisionChecker> planner_checker;  // margin 1e-4 (edge_checker.h)
  std::unique_ptr<CollisionChecker> exact;            // margin 0, for CheckSolution
  PlanningProblem problem;
};

// Aborts on a bad file (tests only). `path` is relative to the runfiles
// root, e.g. "data/scenarios/di_forest.json" or "planning/testdata/x.json".
std::unique_ptr<TestProblem> LoadTestProblem(const std::string& path);
std::unique_ptr<TestProblem> MakeTestProblem(const Scenario& scenario);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_TEST_PROBLEM_H_
