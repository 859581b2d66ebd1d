#include "planning/ompl/ompl_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"
#include "dynamics/integrator.h"
#include "planning/edge_checker.h"

namespace kinoplan {

namespace ob = ompl::base;
namespace oc = ompl::control;

absl::Status OmplPlannerOptions::Validate() const {
  const auto bad = [](const char* field, const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat("ompl.", field, ": ", why));
  };
  if (max_iterations < 1) return bad("max_iterations", absl::StrCat("must be >= 1, got ", max_iterations));
  if (!(propagation_step_s > 0) || !std::isfinite(propagation_step_s)) {
    return bad("propagation_step_s", absl::StrCat("must be finite and > 0, got ", propagation_step_s));
  }
  if (min_control_steps < 1) {
    return bad("min_control_steps", absl::StrCat("must be >= 1, got ", min_control_steps));
  }
  if (max_control_steps < min_control_steps) {
    return bad("max_control_steps", absl::StrCat("must be >= min_control_steps (",
                                                 min_control_steps, "), got ", max_control_steps));
  }
  if (!(default_control_bound > 0) || !std::isfinite(default_control_bound)) {
    return bad("default_control_bound",
               absl::StrCat("must be finite and > 0, got ", default_control_bound));
  }
  if (!(goal_bias >= 0 && goal_bias <= 1)) {
    return bad("goal_bias", absl::StrCat("must be in [0, 1], got ", goal_bias));
  }
  if (!(sst_selection_radius > 0) || !std::isfinite(sst_selection_radius)) {
    return bad("sst_selection_radius", absl::StrCat("must be finite and > 0, got ", sst_selection_radius));
  }
  if (!(sst_pruning_radius > 0) || !std::isfinite(sst_pruning_radius)) {
    return bad("sst_pruning_radius", absl::StrCat("must be finite and > 0, got ", sst_pruning_radius));
  }
  if (!(collision_resolution_s >= 0) || !std::isfinite(collision_resolution_s)) {
    return bad("collision_resolution_s",
               absl::StrCat("must be finite and >= 0, got ", collision_resolution_s));
  }
  return absl::OkStatus();
}

const char* OmplPlannerName(OmplAlgorithm algorithm) {
  switch (algorithm) {
    case OmplAlgorithm::kSst:
      return "ompl_sst";
    case OmplAlgorithm::kRrt:
      return "ompl_rrt";
    case OmplAlgorithm::kKpiece:
      return "ompl_kpiece";
  }
  return "ompl_unknown";
}

OmplPlanner::OmplPlanner(const OmplPlannerOptions& options) : options_(options) {
  const absl::Status s = options_.Validate();
  KINOPLAN_CHECK(s.ok()) << s.message();
}

absl::Status OmplPlanner::ValidateFor(const PlanningProblem& problem) const {
  if (absl::Status s = options_.Validate(); !s.ok()) return s;
  if (problem.goal_state.has_value()) {
    return absl::InvalidArgumentError(
        "goal_state: the OMPL planners plan to the goal region only (no full goal state)");
  }
  return absl::OkStatus();
}

namespace {

constexpr double kMaxSubstepS = 0.01;  // RK4 substep of one propagation step
constexpr double kMaxCost = 1e9;       // upper bound of the cost component

// Integrates `duration` of zero-order-hold control `u` from `x` with RK4 in
// ceil(duration / 0.01) equal substeps, appending a sample (t0 + time, state,
// u) per substep to `traj`; returns the end state. The one propagation of
// the bridge: OMPL's propagator and the solution's conversion both call it.
StateVector SimulateStep(const System& system, StateVector x, const ControlVector& u,
                         double duration, double t0, Trajectory* traj) {
  const int k = std::max(1, static_cast<int>(std::ceil(duration / kMaxSubstepS - 1e-9)));
  const double h = duration / k;
  for (int j = 1; j <= k; ++j) {
    x = Rk4Step(system, x, u, u, h);
    traj->Append(j == k ? t0 + duration : t0 + j * h, x, u);
  }
  return x;
}

uint32_t LocalSeed(uint64_t seed, uint64_t index) {
  // splitmix64 of (seed, index): independent streams per RNG of a run.
  uint64_t z = seed * 0x9E3779B97F4A7C15ULL + (index + 1) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<uint32_t>(z) | 1u;  // OMPL treats seed 0 as "none"
}

// Everything the OMPL callbacks of one Solve() read and count.
struct Run {
  const PlanningProblem* problem = nullptr;
  const System* system = nullptr;
  int n = 0, m = 0;
  uint64_t seed = 1;
  uint64_t next_seed_index = 0;
  int64_t iterations = 0;
  PlannerStats* stats = nullptr;
  StateVector lower, upper;  // sampling bounds of the state part
  // Called with the cost of every goal state a planner accepts.
  std::function<void(double cost)> on_goal_state;
  uint32_t NextSeed() { return LocalSeed(seed, next_seed_index++); }
};

double* Values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* Values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}
StateVector StatePart(const double* v, int n) {
  StateVector x(n);
  for (int i = 0; i < n; ++i) x[i] = v[i];
  return x;
}

// R^(n+1): the state and the cost so far; distance on the state part only.
class StateAndCostSpace : public ob::RealVectorStateSpace {
 public:
  StateAndCostSpace(const Run* run) : ob::RealVectorStateSpace(run->n + 1), run_(run) {
    setName("kinoplan_state_and_cost");
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    const double* va = Values(a);
    const double* vb = Values(b);
    StateVector d(run_->n);
    for (int i = 0; i < run_->n; ++i) d[i] = va[i] - vb[i];
    return run_->system->Canonicalize(d).norm();
  }
  void registerProjections() override;

 private:
  const Run* run_;
};

// KPIECE1's projection: the position, cells of 1/20 of the workspace.
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, const Run* run)
      : ob::ProjectionEvaluator(space), run_(run) {}
  unsigned int getDimension() const override { return 2; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> p) const override {
    const double* v = Values(s);
    p[0] = v[run_->system->position_indices()[0]];
    p[1] = v[run_->system->position_indices()[1]];
  }
  void defaultCellSizes() override {
    const Eigen::Vector2d extent =
        run_->problem->collision->workspace_max() - run_->problem->collision->workspace_min();
    cellSizes_ = {extent[0] / 20.0, extent[1] / 20.0};
  }

 private:
  const Run* run_;
};

void StateAndCostSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<PositionProjection>(this, run_));
}

// Uniform in the sampling bounds (cost component 0), seeded per run.
class SeededStateSampler : public ob::StateSampler {
 public:
  SeededStateSampler(const ob::StateSpace* space, const Run* run, uint32_t seed)
      : ob::StateSampler(space), run_(run) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* s) override {
    double* v = Values(s);
    for (int i = 0; i < run_->n; ++i) v[i] = rng_.uniformReal(run_->lower[i], run_->upper[i]);
    v[run_->n] = 0.0;
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    double* v = Values(s);
    const double* c = Values(near);
    for (int i = 0; i < run_->n; ++i) {
      v[i] = std::clamp(rng_.uniformReal(c[i] - distance, c[i] + distance), run_->lower[i],
                        run_->upper[i]);
    }
    v[run_->n] = c[run_->n];
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double stddev) override {
    double* v = Values(s);
    const double* c = Values(mean);
    for (int i = 0; i < run_->n; ++i) {
      v[i] = std::clamp(rng_.gaussian(c[i], stddev), run_->lower[i], run_->upper[i]);
    }
    v[run_->n] = c[run_->n];
  }

 private:
  const Run* run_;
};

// OMPL's uniform control sampler, seeded per run; counts the iterations.
class SeededControlSampler : public oc::RealVectorControlUniformSampler {
 public:
  SeededControlSampler(const oc::ControlSpace* space, Run* run, uint32_t seed)
      : oc::RealVectorControlUniformSampler(space), run_(run) {
    rng_.setLocalSeed(seed);
  }
  void sample(oc::Control* control) override {
    ++run_->iterations;
    oc::RealVectorControlUniformSampler::sample(control);
  }

 private:
  Run* run_;
};

// RK4 under the control for `duration`, the cost integral added, and the
// step's motion checked (cost component NaN when it is not valid).
class Rk4Propagator : public oc::StatePropagator {
 public:
  Rk4Propagator(const oc::SpaceInformationPtr& si, Run* run, double resolution_s)
      : oc::StatePropagator(si),
        run_(run),
        edges_(*run->system, *run->problem->collision, resolution_s) {}
  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const double* in = Values(state);
    const double* c = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    ControlVector u(run_->m);
    for (int i = 0; i < run_->m; ++i) u[i] = c[i];
    const StateVector x0 = StatePart(in, run_->n);
    step_.clear();
    step_.Append(0.0, x0, u);
    const StateVector x = SimulateStep(*run_->system, x0, u, duration, 0.0, &step_);
    EdgeVerdict verdict;
    {
      internal::ScopedTimer timer(&run_->stats->collision_s);
      verdict = edges_.Check(step_);
    }
    ++run_->stats->edge_checks;
    if (verdict == EdgeVerdict::kCollision) ++run_->stats->edges_in_collision;
    if (verdict == EdgeVerdict::kOutOfBounds) ++run_->stats->edges_out_of_bounds;
    double* out = Values(result);
    for (int i = 0; i < run_->n; ++i) out[i] = x[i];
    out[run_->n] = verdict == EdgeVerdict::kValid
                       ? in[run_->n] + run_->problem->cost.IntegralLinear(u, u, duration)
                       : std::numeric_limits<double>::quiet_NaN();
  }
  bool canPropagateBackward() const override { return false; }

 private:
  Run* run_;
  mutable EdgeChecker edges_;
  mutable Trajectory step_;
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const Run* run)
      : ob::StateValidityChecker(si), run_(run) {}
  bool isValid(const ob::State* s) const override {
    const double* v = Values(s);
    if (!std::isfinite(v[run_->n])) return false;  // reached by an invalid motion
    const StateVector x = StatePart(v, run_->n);
    if (!run_->system->StateWithinBounds(x, 1e-9)) return false;
    return run_->problem->collision->PointFree(run_->system->Position(x));
  }

 private:
  const Run* run_;
};

// |position - goal| <= radius; samples uniform in the disc.
class DiscGoal : public ob::GoalSampleableRegion {
 public:
  DiscGoal(const ob::SpaceInformationPtr& si, const Run* run, double radius, uint32_t seed)
      : ob::GoalSampleableRegion(si), run_(run), radius_(radius) {
    // GoalRegion::isSatisfied is distanceGoal < threshold (strict): the
    // default threshold (machine epsilon) accepts distance 0, inside the disc.
    rng_.setLocalSeed(seed);
  }
  // Every state a planner tests for the goal; the accepted ones go to
  // Run::on_goal_state (the anytime log: OMPL 1.5.2's control::SST does not
  // call ProblemDefinition's intermediate-solution callback, but it tests
  // each new motion's state here and keeps it as its solution when it is
  // the cheapest so far).
  bool isSatisfied(const ob::State* s, double* distance) const override {
    const bool in = ob::GoalRegion::isSatisfied(s, distance);
    if (in && run_->on_goal_state) run_->on_goal_state(Values(s)[run_->n]);
    return in;
  }
  bool isSatisfied(const ob::State* s) const override { return isSatisfied(s, nullptr); }
  double distanceGoal(const ob::State* s) const override {
    const Eigen::Vector2d p = run_->system->Position(StatePart(Values(s), run_->n));
    return std::max(0.0, (p - run_->problem->goal_position).norm() - radius_);
  }
  void sampleGoal(ob::State* s) const override {
    double* v = Values(s);
    for (int i = 0; i < run_->n; ++i) v[i] = rng_.uniformReal(run_->lower[i], run_->upper[i]);
    const double r = radius_ * std::sqrt(rng_.uniform01());
    const double a = rng_.uniformReal(-M_PI, M_PI);
    const auto& idx = run_->system->position_indices();
    v[idx[0]] = run_->problem->goal_position[0] + r * std::cos(a);
    v[idx[1]] = run_->problem->goal_position[1] + r * std::sin(a);
    v[run_->n] = 0.0;
  }
  unsigned int maxSampleCount() const override {
    return std::numeric_limits<unsigned int>::max();
  }

 private:
  const Run* run_;
  double radius_;
  mutable ompl::RNG rng_;
};

// J = integral of the running cost: the difference of the cost components.
class RunningCostObjective : public ob::OptimizationObjective {
 public:
  RunningCostObjective(const ob::SpaceInformationPtr& si, int n)
      : ob::OptimizationObjective(si), n_(n) {
    description_ = "kinoplan running cost (w_t + u'Ru)";
    setCostThreshold(ob::Cost(0.0));
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(Values(b)[n_] - Values(a)[n_]);
  }

 private:
  int n_;
};

// OMPL's planners with their own RNG seeded for the run.
template <class P>
class Seeded : public P {
 public:
  Seeded(const oc::SpaceInformationPtr& si, uint32_t seed) : P(si) { this->rng_.setLocalSeed(seed); }
};

// A component the system canonicalises (wraps) is an angle: [-pi, pi].
bool IsAngle(const System& system, int i) {
  StateVector probe = StateVector::Zero(system.state_dim());
  probe[i] = 7.0;
  return system.Canonicalize(probe)[i] != 7.0;
}

}  // namespace

void OmplPlanner::DoSolve(const PlanningProblem& problem, const Termination& termination,
                          const internal::Deadline& deadline, PlannerResult* result) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  last_ompl_cost_ = std::numeric_limits<double>::quiet_NaN();
  const System& system = *problem.system;
  Run run;
  run.problem = &problem;
  run.system = &system;
  run.n = system.state_dim();
  run.m = system.control_dim();
  run.seed = options_.seed;
  run.stats = &result->stats;
  run.lower.resize(run.n);
  run.upper.resize(run.n);
  const auto& pos = system.position_indices();
  for (int i = 0; i < run.n; ++i) {
    if (i == pos[0] || i == pos[1]) {
      const int axis = i == pos[0] ? 0 : 1;
      run.lower[i] = problem.collision->workspace_min()[axis];
      run.upper[i] = problem.collision->workspace_max()[axis];
    } else if (IsAngle(system, i)) {
      run.lower[i] = -M_PI;
      run.upper[i] = M_PI;
    } else {
      run.lower[i] = problem.SampleLower(i);
      run.upper[i] = problem.SampleUpper(i);
    }
  }

  auto space = std::make_shared<StateAndCostSpace>(&run);
  ob::RealVectorBounds bounds(run.n + 1);
  for (int i = 0; i < run.n; ++i) bounds.setLow(i, run.lower[i]), bounds.setHigh(i, run.upper[i]);
  bounds.setLow(run.n, 0.0);
  bounds.setHigh(run.n, kMaxCost);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([&run](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededStateSampler>(s, &run, run.NextSeed());
  });
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, run.m);
  ob::RealVectorBounds cbounds(run.m);
  for (int i = 0; i < run.m; ++i) {
    const double lo = system.bounds().control_lower[i], hi = system.bounds().control_upper[i];
    cbounds.setLow(i, std::isfinite(lo) ? lo : -options_.default_control_bound);
    cbounds.setHigh(i, std::isfinite(hi) ? hi : options_.default_control_bound);
  }
  cspace->setBounds(cbounds);
  cspace->setControlSamplerAllocator([&run](const oc::ControlSpace* s) -> oc::ControlSamplerPtr {
    return std::make_shared<SeededControlSampler>(s, &run, run.NextSeed());
  });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  si->setStatePropagator(
      std::make_shared<Rk4Propagator>(si, &run, options_.collision_resolution_s));
  si->setStateValidityChecker(std::make_shared<Validity>(si, &run));
  si->setPropagationStepSize(options_.propagation_step_s);
  si->setMinMaxControlDuration(options_.min_control_steps, options_.max_control_steps);
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<> start(space);
    for (int i = 0; i < run.n; ++i) start[i] = problem.start[i];
    start[run.n] = 0.0;
    pdef->addStartState(start);
  }
  pdef->setGoal(std::make_shared<DiscGoal>(si, &run, problem.goal_tolerance * (1 - 1e-6),
                                           run.NextSeed()));
  pdef->setOptimizationObjective(std::make_shared<RunningCostObjective>(si, run.n));
  run.on_goal_state = [&](double cost) {
    if (result->anytime.empty() || cost < result->anytime.back().cost) {
      result->anytime.push_back({deadline.elapsed_s(), run.iterations, cost});
    }
  };

  ob::PlannerPtr planner;
  const uint32_t planner_seed = run.NextSeed();
  switch (options_.algorithm) {
    case OmplAlgorithm::kSst: {
      auto p = std::make_shared<Seeded<oc::SST>>(si, planner_seed);
      p->setGoalBias(options_.goal_bias);
      p->setSelectionRadius(options_.sst_selection_radius);
      p->setPruningRadius(options_.sst_pruning_radius);
      planner = p;
      break;
    }
    case OmplAlgorithm::kRrt: {
      auto p = std::make_shared<Seeded<oc::RRT>>(si, planner_seed);
      p->setGoalBias(options_.goal_bias);
      planner = p;
      break;
    }
    case OmplAlgorithm::kKpiece: {
      auto p = std::make_shared<Seeded<oc::KPIECE1>>(si, planner_seed);
      p->setGoalBias(options_.goal_bias);
      planner = p;
      break;
    }
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  const bool timed = std::isfinite(termination.time_limit_s);
  const int64_t max_iterations = options_.max_iterations;
  const ob::PlannerTerminationCondition ptc([&] {
    return deadline.Expired() || (!timed && run.iterations >= max_iterations);
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  result->stats.samples = run.iterations;
  result->stats.steer_calls = result->stats.edge_checks;

  result->tree.AddRoot(system, problem.start);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    result->anytime.clear();
    result->status = timed ? PlannerStatus::kTimedOut : PlannerStatus::kNoSolution;
    result->message = absl::StrFormat(
        "%s: no exact solution after %d iterations (%s, %.3g m from the goal region)", name(),
        run.iterations, status.asString(), pdef->getSolutionDifference());
    return;
  }
  // The best exact solution, re-simulated from the start: one edge per control.
  oc::PathControl& path = *pdef->getSolutionPath()->as<oc::PathControl>();
  const double ompl_cost = Values(path.getStates().back())[run.n];
  last_ompl_cost_ = ompl_cost;
  StateVector x = problem.start;
  int node = 0;
  for (size_t i = 0; i < path.getControlCount(); ++i) {
    const double* c = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
    ControlVector u(run.m);
    for (int j = 0; j < run.m; ++j) u[j] = c[j];
    const int steps =
        static_cast<int>(std::lround(path.getControlDuration(i) / options_.propagation_step_s));
    KINOPLAN_CHECK(steps >= 1) << path.getControlDuration(i);
    Edge edge;
    edge.trajectory.Append(0.0, x, u);
    for (int s = 0; s < steps; ++s) {
      x = SimulateStep(system, x, u, options_.propagation_step_s, s * options_.propagation_step_s,
                       &edge.trajectory);
    }
    edge.end_state = x;
    edge.duration = edge.trajectory.t.back();
    edge.cost = TrajectoryCost(problem.cost, edge.trajectory);
    node = result->tree.AddChild(system, node, std::move(edge));
  }
  const double cost = result->tree.node(node).cost;
  result->goal_node = node;
  result->status = PlannerStatus::kSolved;
  // The log's last entry is the solution returned: its cost is the tree's
  // (the same integral, summed in another order: equal to ~1e-12).
  if (!result->anytime.empty() &&
      std::abs(result->anytime.back().cost - ompl_cost) <= 1e-9 * std::max(1.0, ompl_cost)) {
    result->anytime.back().cost = cost;
  } else {
    result->anytime.push_back({deadline.elapsed_s(), run.iterations, cost});
  }
  result->message = absl::StrFormat(
      "%s: solved, cost %.6g (OMPL's %.6g) after %d iterations, %d controls", name(), cost,
      ompl_cost, run.iterations, static_cast<int>(path.getControlCount()));
}

}  // namespace kinoplan
