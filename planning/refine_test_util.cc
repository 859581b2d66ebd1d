#include "planning/refine_test_util.h"

#include <fstream>
#include <sstream>

#include "base/check.h"
#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include <nlohmann/json.hpp>
#include "planning/scenario_limits.h"

namespace kinoplan {

std::unique_ptr<StoredPlan> LoadStoredPlan(const std::string& path) {
  std::ifstream in(path);
  KINOPLAN_CHECK(in.good()) << "cannot read " << path;
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  KINOPLAN_CHECK(j.at("format") == "kinoplan.plan/1") << path;
  auto out = std::make_unique<StoredPlan>();
  absl::StatusOr<Scenario> s = LoadScenario(j.at("scenario").get<std::string>());
  KINOPLAN_CHECK(s.ok()) << s.status();
  out->scenario = *std::move(s);
  out->name = out->scenario.name;
  if (out->scenario.system == "kinematic_car") {
    out->system = std::make_unique<KinematicCar>(CarBoundsFromScenario(out->scenario));
  } else {
    KINOPLAN_CHECK(out->scenario.system == "double_integrator_2d") << out->scenario.system;
    out->system =
        std::make_unique<DoubleIntegrator2D>(DoubleIntegratorBoundsFromScenario(out->scenario));
  }
  out->exact = std::make_unique<CollisionChecker>(out->scenario);
  PlanningProblem& p = out->problem;
  p.system = out->system.get();
  p.collision = out->exact.get();
  p.cost = RunningCost{out->scenario.time_weight, out->scenario.control_weight};
  p.start = out->scenario.start;
  p.goal_position = out->scenario.goal_position;
  p.goal_tolerance = out->scenario.goal_tolerance;
  if (out->scenario.goal_state.has_value()) p.goal_state = StateVector(*out->scenario.goal_state);
  const nlohmann::json& sol = j.at("solution");
  const auto& t = sol.at("t");
  for (size_t i = 0; i < t.size(); ++i) {
    const std::vector<double> x = sol.at("x")[i].get<std::vector<double>>();
    const std::vector<double> u = sol.at("u")[i].get<std::vector<double>>();
    out->plan.Append(t[i].get<double>(), Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()),
                     Eigen::Map<const Eigen::VectorXd>(u.data(), u.size()));
  }
  out->cost = j.at("cost").get<double>();
  return out;
}

}  // namespace kinoplan
