#include "tools/problem_factory.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "learning/car_model.h"
#include "planning/scenario_limits.h"
#include "steering/double_integrator_steering.h"
#include "steering/learned_pff_steering.h"

namespace kinoplan {
namespace {

std::string Where(const Scenario& s) { return s.path.empty() ? s.name : s.path; }

}  // namespace

absl::Status ProblemFactoryOptions::Validate() const {
  if (!(collision_margin >= 0) || !std::isfinite(collision_margin)) {
    return absl::InvalidArgumentError(
        absl::StrCat("collision_margin: must be finite and >= 0, got ", collision_margin));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<PlanningSetup>> MakePlanningSetup(
    const Scenario& scenario, const ProblemFactoryOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  auto setup = std::make_unique<PlanningSetup>();
  setup->scenario = scenario;
  const RunningCost cost{scenario.time_weight, scenario.control_weight};
  PlanningProblem& p = setup->problem;

  if (scenario.system == "double_integrator_2d") {
    auto di = std::make_unique<DoubleIntegrator2D>(DoubleIntegratorBoundsFromScenario(scenario));
    absl::StatusOr<std::unique_ptr<DoubleIntegrator2DSteering>> steering =
        DoubleIntegrator2DSteering::Create(*di, cost);
    if (!steering.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Where(scenario), ": cost: ", steering.status().message()));
    }
    setup->steering = std::move(*steering);
    setup->system = std::move(di);
  } else if (scenario.system == "kinematic_car") {
    // Learned PFF steering (steering/learned_pff_steering.h) with the models
    // in options.model_dir, by default the shipped ones (//models:car).
    std::string dir = options.model_dir;
    if (dir.empty()) {
      absl::StatusOr<std::string> shipped = FindShippedCarModels();
      if (!shipped.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat(Where(scenario), ": ", shipped.status().message()));
      }
      dir = *shipped;
    }
    absl::StatusOr<CarPffModels> models = LoadCarPffModels(dir);
    if (!models.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Where(scenario), ": car models: ", models.status().message()));
    }
    // The networks know one running cost: the one of their data set.
    const CarModelConditions trained = ModelConditions(*models);
    if (cost.control_weight.size() != 2 || trained.time_weight != cost.time_weight ||
        trained.control_weight[0] != cost.control_weight[0] ||
        trained.control_weight[1] != cost.control_weight[1]) {
      return absl::InvalidArgumentError(absl::StrCat(
          Where(scenario), ": cost: the car models in ", dir, " were trained for time_weight ",
          trained.time_weight, " and control_weight [", trained.control_weight[0], ", ",
          trained.control_weight[1], "]; train models for this cost with //tools:train"));
    }
    auto car = std::make_unique<KinematicCar>(CarBoundsFromScenario(scenario));
    absl::StatusOr<std::unique_ptr<LearnedPffSteering>> steering =
        LearnedPffSteering::Create(*car, cost, std::move(*models));
    if (!steering.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Where(scenario), ": ", steering.status().message()));
    }
    // Targets farther than the data set's range are extrapolation.
    p.max_radius = trained.max_radius();
    setup->steering = std::move(*steering);
    setup->system = std::move(car);
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat(Where(scenario), ": system: unknown system \"", scenario.system, "\""));
  }

  setup->planner_checker = std::make_unique<CollisionChecker>(scenario, options.collision_margin);
  setup->exact_checker = std::make_unique<CollisionChecker>(scenario, 0.0);
  p.system = setup->system.get();
  p.steering = setup->steering.get();
  p.collision = setup->planner_checker.get();
  p.cost = cost;
  p.start = scenario.start;
  p.goal_position = scenario.goal_position;
  p.goal_tolerance = scenario.goal_tolerance;
  if (scenario.goal_state) p.goal_state = StateVector(*scenario.goal_state);
  if (absl::Status s = p.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(Where(scenario), ": ", s.message()));
  }
  return setup;
}

}  // namespace kinoplan
