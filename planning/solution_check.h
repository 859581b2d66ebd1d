// The INDEPENDENT check of a returned solution, used by the tests and by the
// plan tool for every plan. It trusts nothing the planner computed: it
// re-simulates the trajectory and re-derives collisions and cost.
//
//   CollisionChecker exact(scenario);                  // margin 0: the scenario's own obstacles
//   absl::Status ok = CheckSolution(problem, exact, result.solution, result.cost);
//   if (!ok.ok()) std::cerr << ok.message();           // names the failed property
//
// Properties, in this order (the first failure is reported):
//  1. ValidateTrajectory (sizes, finite, non-decreasing t, jumps as pairs).
//  2. Consecutive samples at most `max_sample_spacing_s` apart (0.05 s).
//  3. x[0] is the problem's start state (1e-9).
//  4. Re-simulated from x[0] with its own controls (RK4 under first-order
//     hold, steps <= resimulation_step_s, ONE pass from the start over the
//     whole trajectory), the state stays within `state_tolerance` (1e-6, max
//     norm) of x[i] at every sample i (so at every edge boundary).
//  5. No collision: the re-simulated positions at every RK4 step (<= 0.01 s
//     apart) are PointFree and the polyline through them is PathFree, with
//     the checker given here (build it with margin 0).
//  6. Ends within goal_tolerance of goal_position; and at goal_state (to
//     state_tolerance) when the problem has one.
//  7. `reported_cost` equals TrajectoryCost(problem.cost, traj) to
//     `cost_relative_tolerance` (1e-9, relative).
//  8. Every state and control within the system's bounds (1e-9).
#ifndef KINOPLAN_PLANNING_SOLUTION_CHECK_H_
#define KINOPLAN_PLANNING_SOLUTION_CHECK_H_

#include "absl/status/status.h"
#include "collision/collision_checker.h"
#include "dynamics/trajectory.h"
#include "planning/problem.h"

namespace kinoplan {

struct SolutionCheckOptions {
  double resimulation_step_s = 0.01;     // RK4 step and collision resolution; > 0
  double state_tolerance = 1e-6;         // re-simulation vs own samples, max norm
  double cost_relative_tolerance = 1e-9; // reported vs integrated cost
  double max_sample_spacing_s = 0.05;    // result.json's sampling promise
  double bounds_tolerance = 1e-9;        // state / control bounds
  absl::Status Validate() const;
};

// OK, or FailedPrecondition naming what failed (and where: sample index,
// time, position). Uses only problem.system, start, goal_*, cost.
absl::Status CheckSolution(const PlanningProblem& problem, const CollisionChecker& checker,
                           const Trajectory& traj, double reported_cost,
                           const SolutionCheckOptions& options = {});

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_SOLUTION_CHECK_H_
