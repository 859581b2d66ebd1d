// The parts every planner loop is built from: one connect step (steer, end
// check, goal check, edge check), the candidate-parent ranking, and the
// neighbour queries, each counted and timed into PlannerStats HERE (the loops
// hold no timers of their own).
//
//   Connector connect(problem, /*steer_tolerance=*/0.3, /*collision_resolution_s=*/0.01,
//                     &result->stats);
//   ParentRanking parents(system.state_dim());
//   const ConnectTarget target = ConnectTarget::Partial(p);
//   parents.Rank(tree, candidate_nodes, target, &connect);   // cost-to-come + SegCost
//   Edge edge;
//   for (int j : parents.Sorted()) {                         // or parents.Best()
//     if (connect.TryConnect(tree.node(parents.node(j)), target, &edge) ==
//         ConnectOutcome::kConnected) {
//       tree.AddChild(system, parents.node(j), std::move(edge));
//       break;
//     }
//   }
//
// TryConnect, in this order (each rejection counted once, as named):
//  1. steer (partial target: SteerPartial; full target: SteerFull); false
//     -> kSteerFailed (stats.steer_failures);
//  2. the edge must end at the target: partial, position within
//     steer_tolerance; full, every state component within
//     kFullSteerTolerance (max norm); a goal target must also end within
//     problem.goal_tolerance of problem.goal_position -> kMissedTarget
//     (stats.steer_rejected_error);
//  3. optional cost bound: from.cost + edge.cost < cost_below, else
//     kNotCheaper (not counted: rewiring / goal improvement only);
//  4. edge check (edge_checker.h) -> kInCollision / kOutOfBounds
//     (stats.edges_in_collision / edges_out_of_bounds);
// and kConnected: *edge is the valid edge (move it into the tree).
// Every call counts steer_calls and edge_checks as it reaches them, and adds
// its wall time to steer_s / collision_s; SegCost calls count
// segcost_evaluations (a batch of k counts k) and segcost_batches.
#ifndef KINOPLAN_PLANNING_CONNECT_H_
#define KINOPLAN_PLANNING_CONNECT_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "collision/collision_checker.h"
#include "dynamics/types.h"
#include "planning/edge_checker.h"
#include "planning/neighbor_index.h"
#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/tree.h"
#include "steering/steering.h"

namespace kinoplan {

// A full-state TPBVP edge must end this close (max norm over the state) to
// its target state: the full steering is exact (steering.h), so this only
// absorbs round-off.
inline constexpr double kFullSteerTolerance = 1e-6;

// What a connection aims for. A full target refers to a state the caller
// keeps alive for the duration of the call.
struct ConnectTarget {
  // A position; the other state components free (PFF).
  static ConnectTarget Partial(const Eigen::Vector2d& position, bool goal = false) {
    ConnectTarget t;
    t.position = position;
    t.goal = goal;
    return t;
  }
  // A full state (exact TPBVP).
  static ConnectTarget Full(const StateVector& state, bool goal = false) {
    ConnectTarget t;
    t.state = &state;
    t.goal = goal;
    return t;
  }
  bool full() const { return state != nullptr; }

  const StateVector* state = nullptr;                   // full target, or nullptr
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   // partial target
  bool goal = false;  // the edge must also end in the problem's goal region
};

enum class ConnectOutcome {
  kConnected,
  kSteerFailed,   // the steering found no trajectory
  kMissedTarget,  // ended beyond the tolerance of the target / outside the goal region
  kNotCheaper,    // the cost bound was not met (the edge was not checked)
  kInCollision,
  kOutOfBounds,   // the system's state / control bounds
};

class Connector {
 public:
  // `problem` and `stats` must outlive the connector.
  Connector(const PlanningProblem& problem, double steer_tolerance,
            double collision_resolution_s, PlannerStats* stats);

  // The steering's SegCost* (counted and timed).
  double SegCostFull(const StateVector& from, const StateVector& to);
  void SegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                           const Eigen::Vector2d& to, Eigen::Ref<Eigen::VectorXd> costs);

  // The connect step of the header from the tree node `from`. `edge` is
  // scratch the caller reuses; on kConnected it holds the valid edge.
  // `cost_below`: reject with kNotCheaper unless from.cost + edge.cost is
  // below it (checked before the edge check).
  ConnectOutcome TryConnect(const TreeNode& from, const ConnectTarget& target, Edge* edge,
                            std::optional<double> cost_below = std::nullopt);

  // Whether `edge` ends at `target` (step 2 of the header).
  bool EndsAt(const Edge& edge, const ConnectTarget& target) const;

 private:
  const PlanningProblem& problem_;
  const System& system_;
  Steering& steering_;
  EdgeChecker edges_;
  double steer_tolerance_;
  PlannerStats* stats_;
};

// Candidate parents of one target ranked by cost-to-come + SegCost (one
// SegCostPartialBatch for a partial target, SegCostFull per candidate for a
// full one). Scratch is reused across calls.
class ParentRanking {
 public:
  explicit ParentRanking(int state_dim);

  // Ranks the tree nodes `nodes` (kept in this order: position j below is
  // nodes[j]) as parents of `target`.
  void Rank(const Tree& tree, const std::vector<int>& nodes, const ConnectTarget& target,
            Connector* connect);

  int size() const { return static_cast<int>(nodes_.size()); }
  int node(int j) const { return nodes_[j]; }
  // cost-to-come of node(j) + SegCost(node(j), target).
  double total(int j) const { return totals_[j]; }
  // The position of the least total, the first one among ties; -1 when no
  // total is below +inf (no candidate can steer to the target).
  int Best() const;
  // Positions ordered by total, ties in the given order (stable).
  const std::vector<int>& Sorted();

 private:
  int dim_;
  std::vector<int> nodes_;
  Eigen::MatrixXd states_;
  Eigen::VectorXd costs_;
  std::vector<double> totals_;
  std::vector<int> order_;
};

// The neighbour index of the positions, queries counted and timed
// (stats.neighbor_queries, neighbor_s).
class CountedNeighborIndex {
 public:
  // The grid covers `workspace`'s box, cells of about `cell_size` (> 0, may
  // be +inf: neighbor_index.h).
  CountedNeighborIndex(const CollisionChecker& workspace, double cell_size, PlannerStats* stats)
      : index_(workspace.workspace_min(), workspace.workspace_max(), cell_size), stats_(stats) {}

  void Insert(int id, const Eigen::Vector2d& position) { index_.Insert(id, position); }
  int size() const { return index_.size(); }
  // NeighborIndex::Regrid, timed in stats.neighbor_s (not a query).
  void Regrid(double cell_size);
  void Radius(const Eigen::Vector2d& query, double r, std::vector<int>* out);
  int Nearest(const Eigen::Vector2d& query);

 private:
  NeighborIndex index_;
  PlannerStats* stats_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_CONNECT_H_
