#include "planning/setup.h"

#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "learning/car_model.h"
#include "planning/sampler.h"
#include "planning/scenario_limits.h"
#include "steering/double_integrator_steering.h"
#include "steering/learned_pff_steering.h"

namespace kinoplan {
namespace {

// What a system entry builds; the problem's max_radius comes with the
// steering (a learned steering is only valid over its data set's range).
struct SystemParts {
  std::unique_ptr<System> system;
  std::unique_ptr<Steering> steering;
  double max_radius = std::numeric_limits<double>::infinity();
};

// Errors are InvalidArgument without the scenario prefix (the caller adds it).
absl::StatusOr<SystemParts> BuildDoubleIntegrator(const Scenario& scenario, const RunningCost& cost,
                                                  const std::string& /*model_dir*/) {
  // `limits.velocity` bounds each velocity component; unbounded by default.
  auto di = std::make_unique<DoubleIntegrator2D>(
      BoundsFromScenarioLimits(scenario, Bounds::Unbounded(4, 2), {2, 3}));
  absl::StatusOr<std::unique_ptr<DoubleIntegrator2DSteering>> steering =
      DoubleIntegrator2DSteering::Create(*di, cost);
  if (!steering.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("cost: ", steering.status().message()));
  }
  SystemParts parts;
  parts.steering = std::move(*steering);
  parts.system = std::move(di);
  return parts;
}

// Learned PFF steering (steering/learned_pff_steering.h) with the models in
// model_dir.
absl::StatusOr<SystemParts> BuildKinematicCar(const Scenario& scenario, const RunningCost& cost,
                                              const std::string& model_dir) {
  absl::StatusOr<CarPffModels> models = LoadCarPffModels(model_dir);
  if (!models.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("car models: ", models.status().message()));
  }
  // The networks know one running cost: the one of their data set.
  const CarModelConditions trained = ModelConditions(*models);
  if (cost.control_weight.size() != 2 || trained.time_weight != cost.time_weight ||
      trained.control_weight[0] != cost.control_weight[0] ||
      trained.control_weight[1] != cost.control_weight[1]) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cost: the car models in ", model_dir, " were trained for time_weight ",
        trained.time_weight, " and control_weight [", trained.control_weight[0], ", ",
        trained.control_weight[1], "]; train models for this cost with //tools:train"));
  }
  // `limits.velocity` bounds the speed, `limits.control` [[omega], [a]];
  // what is not given keeps KinematicCar::DefaultBounds() (|v|, |omega|, |a| <= 2).
  auto car = std::make_unique<KinematicCar>(
      BoundsFromScenarioLimits(scenario, KinematicCar::DefaultBounds(), {KinematicCar::kV}));
  absl::StatusOr<std::unique_ptr<LearnedPffSteering>> steering =
      LearnedPffSteering::Create(*car, cost, std::move(*models));
  if (!steering.ok()) return absl::InvalidArgumentError(steering.status().message());
  SystemParts parts;
  // Targets farther than the data set's range are extrapolation.
  parts.max_radius = trained.max_radius();
  parts.steering = std::move(*steering);
  parts.system = std::move(car);
  return parts;
}

// The systems: one entry each (adding a system is adding an entry).
struct SystemEntry {
  const char* name;      // Scenario::system
  bool needs_model_dir;  // SetupOptions::model_dir required
  absl::StatusOr<SystemParts> (*build)(const Scenario& scenario, const RunningCost& cost,
                                       const std::string& model_dir);
};

constexpr SystemEntry kSystems[] = {
    {"double_integrator_2d", false, &BuildDoubleIntegrator},
    {"kinematic_car", true, &BuildKinematicCar},
};

const SystemEntry* FindSystem(absl::string_view name) {
  for (const SystemEntry& e : kSystems) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

std::string Where(const Scenario& s) { return s.path.empty() ? s.name : s.path; }

}  // namespace

absl::Status SetupOptions::Validate() const {
  if (!(collision_margin >= 0) || !std::isfinite(collision_margin)) {
    return absl::InvalidArgumentError(
        absl::StrCat("collision_margin: must be finite and >= 0, got ", collision_margin));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<PlanningSetup>> MakePlanningSetup(const Scenario& scenario,
                                                                 const SetupOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  const SystemEntry* entry = FindSystem(scenario.system);
  if (entry == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat(Where(scenario), ": system: unknown system \"", scenario.system, "\""));
  }
  if (entry->needs_model_dir && options.model_dir.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(Where(scenario), ": model_dir: ", entry->name,
                     " needs a directory of learned models (none given; the shipped ones are "
                     "//models:car, learning/car_model.h FindShippedCarModels)"));
  }
  const RunningCost cost{scenario.time_weight, scenario.control_weight};
  absl::StatusOr<SystemParts> parts = entry->build(scenario, cost, options.model_dir);
  if (!parts.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(Where(scenario), ": ", parts.status().message()));
  }

  std::unique_ptr<PlanningSetup> setup(new PlanningSetup);
  setup->scenario_ = scenario;
  setup->system_ = std::move(parts->system);
  setup->steering_ = std::move(parts->steering);
  setup->planner_checker_ = std::make_unique<CollisionChecker>(scenario, options.collision_margin);
  setup->exact_checker_ = std::make_unique<CollisionChecker>(scenario, 0.0);
  PlanningProblem& p = setup->problem_;
  p.system = setup->system_.get();
  p.steering = setup->steering_.get();
  p.collision = setup->planner_checker_.get();
  p.cost = cost;
  p.start = scenario.start;
  p.goal_position = scenario.goal_position;
  p.goal_tolerance = scenario.goal_tolerance;
  if (scenario.goal_state) p.goal_state = StateVector(*scenario.goal_state);
  p.max_radius = parts->max_radius;
  // Once per scenario: the free area the planners' default radius rule needs.
  p.free_area_draws = kFreeAreaDraws;
  p.free_area = EstimateFreeArea(*p.collision, p.free_area_draws);
  if (absl::Status s = p.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(Where(scenario), ": ", s.message()));
  }
  return setup;
}

absl::StatusOr<std::unique_ptr<PlanningSetup>> LoadPlanningSetup(const std::string& scenario_path,
                                                                 const SetupOptions& options) {
  absl::StatusOr<Scenario> scenario = LoadScenario(scenario_path);
  if (!scenario.ok()) return scenario.status();
  return MakePlanningSetup(*scenario, options);
}

std::vector<std::string> SetupSystemNames() {
  std::vector<std::string> names;
  for (const SystemEntry& e : kSystems) names.push_back(e.name);
  return names;
}

bool SystemNeedsModelDir(absl::string_view system) {
  const SystemEntry* e = FindSystem(system);
  return e != nullptr && e->needs_model_dir;
}

}  // namespace kinoplan
