// Velocity descent along a solved tree's solution path (kinoplan's FMT*PFF,
// planning/fmt_pff.h's deviation 8): the path's positions stay, the
// velocities at its intermediate nodes move to lower the path's cost, every
// edge an exact full-state TPBVP, steered and checked before it is kept.
//
//   Connector connect(problem, 0.3, 0.01, &result->stats);
//   const VelocityDescentOutcome o = DescendPathVelocities(
//       problem, samples.Target(SampleSet::kGoal), VelocityDescentOptions{}, deadline,
//       &connect, &tree, goal_node);
//   if (o.improved) { /* tree.node(goal_node).cost == o.cost, lower than before */ }
//
// The path root = x_0, x_1 .. x_{m-1}, goal leaf x_m (its edge to the goal
// target: partial SteerPartial, or SteerFull for a full goal state). The
// start x_0 and every position p_i are fixed; each sweep visits i = 1 ..
// m-1 in order and minimises over v_i the local cost
//   L(v) = SegCostFull(x_{i-1}, (p_i, v)) + C((p_i, v), x_{i+1})
// (C: SegCostFull to x_{i+1}, or the goal edge's SegCost when i = m-1) by a
// compass search from v_i (8 directions; the step doubled after a move,
// quartered when none improves, down to min_step), states outside the
// system's bounds excluded. The minimiser is then made feasible: both edges
// steered and checked (connect.h's TryConnect, ending at the states to
// kFullSteerTolerance, collision and bounds); when they are not, the move
// is halved towards v_i up to `backtracks` times, else v_i stays. So every
// accepted state has its two edges valid with the neighbours' states of
// that moment; a sweep lowers the path's cost or leaves it. Sweeps stop
// after max_sweeps, when a sweep gains less than min_gain (relative), or at
// the deadline (checked before every node; the tree is unchanged if it
// passes before the result is applied).
// Applying (only when the path's cost fell below the tree's): from the first moved node on, every path node gets a new
// tree node (Tree::AddChild with the re-steered, re-checked edge), and the
// goal leaf is moved under the last (Tree::MoveLeaf); the old nodes and
// their subtrees stay as they were. Every re-steered edge is checked again
// (TryConnect): any failure leaves the tree unchanged (a guard: the edges
// were checked when accepted). Needs problem.steering->supports_full() and
// the double integrator's state (x, y, vx, vy).
#ifndef KINOPLAN_PLANNING_VELOCITY_DESCENT_H_
#define KINOPLAN_PLANNING_VELOCITY_DESCENT_H_

#include <cstdint>
#include <limits>

#include "absl/status/status.h"
#include "planning/connect.h"
#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/tree.h"

namespace kinoplan {

struct VelocityDescentOptions {
  int max_sweeps = 4;        // >= 1
  double min_gain = 1e-3;    // a sweep gaining less (relative) is the last; >= 0
  double initial_step = 0.5; // m/s, scaled by max(1, |v_i|); > 0
  double min_step = 0.02;    // m/s; > 0
  int max_iterations = 30;   // compass iterations per node and sweep; >= 1
  int backtracks = 3;        // halvings of an infeasible move; >= 0

  absl::Status Validate() const;
};

struct VelocityDescentOutcome {
  bool improved = false;   // the tree's goal cost was lowered
  bool timed_out = false;  // the deadline passed before applying (tree unchanged)
  double cost = std::numeric_limits<double>::infinity();  // the tree's goal cost afterwards
  int sweeps = 0;
  int64_t moved = 0;       // accepted velocity moves (all sweeps)
  int64_t rejected = 0;    // minimisers whose edges failed and were not recovered
  int64_t added = 0;       // tree nodes added
};

// `goal` is the goal's connect target (goal = true); `goal_node` a leaf of
// `tree`; options valid. Only the tree's path to goal_node changes.
VelocityDescentOutcome DescendPathVelocities(const PlanningProblem& problem,
                                             const ConnectTarget& goal,
                                             const VelocityDescentOptions& options,
                                             const internal::Deadline& deadline,
                                             Connector* connect, Tree* tree, int goal_node);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_VELOCITY_DESCENT_H_
