// A planning problem: the parts a planner is handed (OMPL-style) and the
// start / goal it must connect.
//
//   DoubleIntegrator2D di;
//   DoubleIntegrator2DSteering steering(di, cost);
//   CollisionChecker checker(scenario, /*margin=*/1e-4);
//   PlanningProblem problem;
//   problem.system = &di;
//   problem.steering = &steering;
//   problem.collision = &checker;
//   problem.cost = cost;
//   problem.start = scenario.start;
//   problem.goal_position = scenario.goal_position;
//   problem.goal_tolerance = scenario.goal_tolerance;
//   absl::Status ok = problem.Validate();
//
// The problem does not own its parts; they must outlive every Solve().
// The planner samples the *partial state* (the position, System::Position)
// inside the collision checker's workspace; full-state samplers draw the other
// state components uniformly in [full_sample_lower, full_sample_upper].
#ifndef KINOPLAN_PLANNING_PROBLEM_H_
#define KINOPLAN_PLANNING_PROBLEM_H_

#include <limits>
#include <optional>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "collision/collision_checker.h"
#include "dynamics/running_cost.h"
#include "dynamics/system.h"
#include "dynamics/types.h"
#include "steering/steering.h"

namespace kinoplan {

struct PlanningProblem {
  const System* system = nullptr;               // the dynamics; == &steering->system()
  Steering* steering = nullptr;                 // SegCost / Steer (mutable scratch inside)
  const CollisionChecker* collision = nullptr;  // validity of positions and edges
  RunningCost cost;                             // c(x, u); must equal steering->running_cost()
  StateVector start;                            // full start state, collision-free
  Eigen::Vector2d goal_position = Eigen::Vector2d::Zero();  // partial goal state
  double goal_tolerance = 0.3;                  // a solution ends within this distance (> 0)
  std::optional<StateVector> goal_state;        // full goal state, reached exactly when given
  // Bounds of the sampled non-position state components for full-state
  // samplers (the position entries are ignored: positions come from the
  // workspace). Empty: DefaultFullSampleBounds().
  StateVector full_sample_lower, full_sample_upper;
  // Upper bound on any connection radius, from whoever set up the steering
  // (a learned steering is only valid over a bounded relative range); +inf
  // for none.
  double max_radius = std::numeric_limits<double>::infinity();
  // The Monte-Carlo free area of the workspace (sampler.h's EstimateFreeArea
  // on `collision`, its default seed) with free_area_draws draws, computed
  // once per scenario by whoever set the problem up (setup.h does, for the
  // planners' default 20,000 draws); the radius rules use it when their draw
  // count matches, else draw their own (the same value: the estimate is
  // deterministic). 0 draws: none given.
  int free_area_draws = 0;
  double free_area = 0.0;

  // OK when every part is set and consistent: dimensions, cost equal to the
  // steering's, start and goal inside the workspace, start collision-free and
  // within the state bounds, goal state (if any) at the goal position, valid
  // sample bounds. The messages name the field.
  absl::Status Validate() const;

  // free_area when it was estimated with `draws` draws, else nullopt.
  std::optional<double> FreeArea(int draws) const {
    if (free_area_draws > 0 && free_area_draws == draws) return free_area;
    return std::nullopt;
  }

  // The lower / upper sample bound actually used for state component i.
  double SampleLower(int i) const;
  double SampleUpper(int i) const;
};

// Default bounds of the sampled non-position components: the system's state
// bounds where finite, else [-2, 2] (the velocity box of the issue).
void DefaultFullSampleBounds(const System& system, StateVector* lower, StateVector* upper);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_PROBLEM_H_
