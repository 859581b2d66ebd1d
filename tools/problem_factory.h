// The ONE place that turns a scenario into planning parts: the system, its
// steering, the collision checkers and the PlanningProblem. New systems (the
// learned car steering) add their branch in MakePlanningSetup().
//
//   ProblemFactoryOptions o;                  // o.model_dir for learned steering
//   absl::StatusOr<std::unique_ptr<PlanningSetup>> s = MakePlanningSetup(scenario, o);
//   if (!s.ok()) { std::cerr << s.status().message(); return 2; }
//   PlannerResult r = planner.Solve((*s)->problem, stop);
//   CheckSolution((*s)->problem, *(*s)->exact_checker, r.solution, r.cost);
#ifndef KINOPLAN_TOOLS_PROBLEM_FACTORY_H_
#define KINOPLAN_TOOLS_PROBLEM_FACTORY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "collision/collision_checker.h"
#include "collision/scenario.h"
#include "dynamics/system.h"
#include "planning/problem.h"
#include "steering/steering.h"

namespace kinoplan {

struct ProblemFactoryOptions {
  // Directory of learned models, for systems whose steering needs them
  // ("" = the shipped default of that system).
  std::string model_dir;
  // Extra inflation of the planner's collision checker; the independent
  // check uses none. 1e-4 covers the <= 1e-6 disagreement of the planner's
  // polyline and the check's re-simulation (planning/edge_checker.h).
  double collision_margin = 1e-4;

  absl::Status Validate() const;
};

// Owns every part; `problem` points into them.
struct PlanningSetup {
  Scenario scenario;
  std::unique_ptr<System> system;
  std::unique_ptr<Steering> steering;
  std::unique_ptr<CollisionChecker> planner_checker;  // with collision_margin
  std::unique_ptr<CollisionChecker> exact_checker;    // margin 0: for CheckSolution
  PlanningProblem problem;
};

// InvalidArgument / Unimplemented naming the scenario file and field.
absl::StatusOr<std::unique_ptr<PlanningSetup>> MakePlanningSetup(
    const Scenario& scenario, const ProblemFactoryOptions& options);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_PROBLEM_FACTORY_H_
