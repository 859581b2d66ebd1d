// Kino-RRT* (Zheng & Tsiotras 2021, the baseline of the FMT*PFF paper): RRT*
// that samples POSITIONS, extends with the partial-final-state-free (PFF)
// steering from the best near parent, and rewires near nodes with the exact
// full-state TPBVP. Anytime: every improvement of the best solution is
// logged with its time.
//
//   KinoRrtStar planner(KinoRrtStarOptions{});
//   Termination stop;  stop.time_limit_s = 1.0;      // and/or options.max_iterations
//   PlannerResult r = planner.Solve(problem, stop);
//   for (const AnytimeEntry& e : r.anytime) { ... e.time_s, e.cost ... }
//
// One iteration:
//   p = uniform free position; r = the FMT* rule for n = |tree| (shrinking, capped)
//   X = nodes within r of p; if X is empty, p is pulled to distance r of the
//       nearest node (the classic RRT steer-towards) and X = nodes near it
//   parents in order of cost(x) + SegCostPartial(x, p) (one batched call):
//       the first whose SteerPartial edge ends within steer_tolerance of p
//       and is valid gives the new node x_new (at the edge's end state)
//   rewire: for q within r of x_new: if cost(x_new) + SegCostFull(x_new, q)
//       < cost(q), SteerFull(x_new, q) (exact: ends at q's state, so q's
//       children's edges stay attached); if valid, q's parent becomes x_new
//       and the cost decrease propagates through q's subtree
//   goal: a special leaf at the goal target (goal_region.h). Whenever the
//       tree changed, the nodes within r of the goal are ranked by cost +
//       SegCost to the goal (partial, or full for a full goal state) and the
//       best that improves the goal's cost and
//       has a valid edge becomes its parent; rewiring lowers the goal's cost
//       through the subtree propagation.
// Costs-to-come are true edge costs. Rewiring needs an exact full-state
// steering: a steering without supports_full() is refused (kInvalidInput).
// Termination: max_iterations samples, or the time limit, whichever first
// (checked before every iteration; the steering's stop request, planner.h,
// ends a long steer call at the same deadline); the best solution so far is
// returned (kSolved), else kNoSolution / kTimedOut.
// In the code (kino_rrt_star.cc) one iteration is RrtSearch's NearSet,
// ChooseParent, Rewire and ImproveGoal, built on connect.h (TryConnect,
// ParentRanking) and connection_radius.h (ConnectionRadiusRule).
#ifndef KINOPLAN_PLANNING_KINO_RRT_STAR_H_
#define KINOPLAN_PLANNING_KINO_RRT_STAR_H_

#include <cstdint>
#include <limits>
#include <string>

#include "absl/status/status.h"
#include "planning/planner.h"
#include "planning/sampler.h"
#include "planning/problem.h"

namespace kinoplan {

struct KinoRrtStarOptions {
  // Number of iterations (position samples drawn); >= 1.
  int max_iterations = 1000;
  // Seed of the run's std::mt19937_64.
  uint64_t seed = 1;
  // Fixed connection radius; 0 = the FMT* rule with n = number of tree nodes
  // (connection_radius.h, d = 2, free area), re-evaluated every iteration.
  double radius = 0.0;
  // eta of the default rule; > 0.
  double radius_eta = 1.0;
  // Cap on the radius; > 0.
  double max_radius = std::numeric_limits<double>::infinity();
  // A PFF edge is kept only if it ends within this distance of its target; > 0.
  double steer_tolerance = 0.3;
  // Time step of the densified collision polyline (edge_checker.h); >= 0.
  double collision_resolution_s = 0.01;
  // Parents tried per sample, in order of cost + SegCost, before the sample
  // is dropped; >= 1.
  int max_parent_attempts = 4;
  // Monte-Carlo draws for the free-area estimate of the default radius.
  int free_area_draws = kFreeAreaDraws;  // sampler.h

  absl::Status Validate() const;
};

class KinoRrtStar final : public Planner {
 public:
  explicit KinoRrtStar(KinoRrtStarOptions options) : options_(options) {}

  std::string name() const override { return "kino_rrt_star"; }
  const KinoRrtStarOptions& options() const { return options_; }

 private:
  absl::Status ValidateFor(const PlanningProblem& problem) const override;
  void DoSolve(const PlanningProblem& problem, const Termination& termination,
               const internal::Deadline& deadline, PlannerResult* result) override;

  KinoRrtStarOptions options_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_KINO_RRT_STAR_H_
