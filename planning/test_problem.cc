#include "planning/test_problem.h"

#include <utility>

#include "base/check.h"
#include "planning/scenario_limits.h"
#include "steering/double_integrator_steering.h"

namespace kinoplan {

std::unique_ptr<TestProblem> MakeTestProblem(const Scenario& scenario) {
  KINOPLAN_CHECK(scenario.system == "double_integrator_2d") << scenario.system;
  auto p = std::make_unique<TestProblem>();
  p->scenario = scenario;
  p->system = std::make_unique<DoubleIntegrator2D>(DoubleIntegratorBoundsFromScenario(scenario));
  RunningCost cost{scenario.time_weight, scenario.control_weight};
  p->steering = std::make_unique<DoubleIntegrator2DSteering>(*p->system, cost);
  p->planner_checker = std::make_unique<CollisionChecker>(scenario, 1e-4);
  p->exact = std::make_unique<CollisionChecker>(scenario, 0.0);
  PlanningProblem& pr = p->problem;
  pr.system = p->system.get();
  pr.steering = p->steering.get();
  pr.collision = p->planner_checker.get();
  pr.cost = cost;
  pr.start = scenario.start;
  pr.goal_position = scenario.goal_position;
  pr.goal_tolerance = scenario.goal_tolerance;
  if (scenario.goal_state) pr.goal_state = StateVector(*scenario.goal_state);
  return p;
}

std::unique_ptr<TestProblem> LoadTestProblem(const std::string& path) {
  absl::StatusOr<Scenario> s = LoadScenario(path);
  KINOPLAN_CHECK(s.ok()) << s.status();
  return MakeTestProblem(*s);
}

}  // namespace kinoplan
