// The exact rewire pass of kinoplan's FMT*PFF (planning/fmt_pff.h): the
// cheapest start -> goal path over a solved tree's nodes, their states
// fixed, with exact full-state TPBVP edges between them, applied to the tree.
//
//   Connector connect(problem, 0.3, 0.01, &result->stats);
//   const ExactRewireOutcome o = ExactRewire(problem, samples.Target(SampleSet::kGoal),
//                                            /*radius=*/8.0, /*cost_bound=*/best * (1 + 1e-9),
//                                            deadline, &connect, &result->stats, &tree, goal);
//   if (o.improved) { /* tree.node(goal).cost == o.cost, lower than before */ }
//
// The graph (lazy A* from the tree's root, nodes = the tree's nodes with
// their states fixed, the goal node a leaf of the tree):
//  - the tree's own edges (valid, cost known, no steering);
//  - TPBVP edges u -> w for every node w within `radius` of u (position):
//    ranked by SegCostFull, steered (SteerFull), checked to end at w's state
//    (kFullSteerTolerance) and checked (EdgeChecker) only when popped
//    (connect.h's TryConnect);
//  - goal edges from EVERY settled node u to the goal target (partial:
//    SegCostPartial / SteerPartial + the goal tolerance; full goal state:
//    SegCostFull / SteerFull), likewise steered and checked when popped.
// Key g + h with h(v) = SegCost(v, goal target): the obstacle-free optimum,
// admissible and consistent for an exact steering (supports_full()), so the
// first pop of the goal is the optimum over the graph. A push with
// g + SegCost + h >= cost_bound is dropped (the caller's best known cost).
// An edge whose true cost exceeds its SegCost is pushed again with the true
// cost (the closed forms agree, so this is a guard, not a path).
// Never worse than the tree: its edges are in the graph; when cost_bound is
// above the tree's goal cost the tree's path survives every prune.
// through_states (fmt_pff.h's deviation 5; the double integrator's state
// (x, y, vx, vy)): when a settled vertex u first has tree node w within
// `radius`, a second vertex at w's position is added, its velocity the one
// minimising SegCostFull(u, (p_w, v)) + SegCost((p_w, v), goal target) (the
// velocity best for passing through p_w towards the goal, obstacle-free),
// found by a compass search from w's own velocity; kept when cheaper than
// w's state that way. It is in the index (TPBVP edges from and to it like
// any node) and has an edge u -> it pushed. The graph only gains vertices:
// never costlier than without them.
// Applying: along the found path in order from the root, each node whose
// edge differs gets it with Tree::Reparent (the edge ends at the node's
// state, so its subtree stays attached, costs follow), the goal with
// Tree::MoveLeaf; a through state on the path becomes a new tree node
// (Tree::AddChild), the only nodes the tree gains. The deadline is checked before every pop; when it passes
// the tree is left as it was.
#ifndef KINOPLAN_PLANNING_EXACT_REWIRE_H_
#define KINOPLAN_PLANNING_EXACT_REWIRE_H_

#include <cstdint>
#include <functional>
#include <limits>

#include "planning/connect.h"
#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/tree.h"

namespace kinoplan {

struct ExactRewireOutcome {
  bool improved = false;   // the tree's goal cost was lowered
  bool timed_out = false;  // the deadline passed (the tree is unchanged)
  // The tree's goal cost afterwards.
  double cost = std::numeric_limits<double>::infinity();
  int64_t settled = 0;     // nodes popped
  int64_t reparented = 0;  // path nodes that got a new edge (goal included)
};

// An optional call during a pass: `fn` runs once, before the first pop
// after the deadline's clock passes `at_s` (fmt_pff.h's deviation 9: the
// deferred first report). Not called when the pass ends earlier.
struct RewireMilestone {
  double at_s = std::numeric_limits<double>::infinity();
  std::function<void()> fn;
};

// `goal` is the goal's connect target (goal = true); `goal_node` a leaf of
// `tree` reached through the tree; radius > 0; problem.steering must
// supports_full(). `connect` counts into `stats` (the same stats).
// path_only: the graph's nodes are only those of the tree's root -> goal
// path (a shortcut pass over the solution: far cheaper, never worse).
// through_states: add the through states above (state_dim() must be 4).
ExactRewireOutcome ExactRewire(const PlanningProblem& problem, const ConnectTarget& goal,
                               double radius, double cost_bound,
                               const internal::Deadline& deadline, Connector* connect,
                               PlannerStats* stats, Tree* tree, int goal_node,
                               bool path_only = false, bool through_states = false,
                               const RewireMilestone* milestone = nullptr);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_EXACT_REWIRE_H_
