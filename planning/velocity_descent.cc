#include "planning/velocity_descent.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "base/check.h"
#include "planning/compass_search.h"

namespace kinoplan {

absl::Status VelocityDescentOptions::Validate() const {
  if (max_sweeps < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("velocity_descent.max_sweeps: must be >= 1, got ", max_sweeps));
  }
  if (!(min_gain >= 0) || !std::isfinite(min_gain)) {
    return absl::InvalidArgumentError(
        absl::StrCat("velocity_descent.min_gain: must be finite and >= 0, got ", min_gain));
  }
  if (!(initial_step > 0) || !std::isfinite(initial_step)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "velocity_descent.initial_step: must be finite and > 0, got ", initial_step));
  }
  if (!(min_step > 0) || !std::isfinite(min_step)) {
    return absl::InvalidArgumentError(
        absl::StrCat("velocity_descent.min_step: must be finite and > 0, got ", min_step));
  }
  if (max_iterations < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "velocity_descent.max_iterations: must be >= 1, got ", max_iterations));
  }
  if (backtracks < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("velocity_descent.backtracks: must be >= 0, got ", backtracks));
  }
  return absl::OkStatus();
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class Descent {
 public:
  Descent(const PlanningProblem& problem, const ConnectTarget& goal,
          const VelocityDescentOptions& options, const internal::Deadline& deadline,
          Connector* connect, Tree* tree, int goal_node)
      : problem_(problem),
        system_(*problem.system),
        goal_(goal),
        o_(options),
        deadline_(deadline),
        connect_(*connect),
        tree_(*tree),
        goal_node_(goal_node),
        ids_(tree->PathNodes(goal_node)) {
    m_ = static_cast<int>(ids_.size()) - 1;  // x_m is the goal leaf
    for (int i = 0; i < m_; ++i) x_.push_back(tree->node(ids_[i]).state);
    for (int i = 1; i <= m_; ++i) edge_cost_.push_back(tree->node(ids_[i]).edge.cost);
  }

  VelocityDescentOutcome Run() {
    VelocityDescentOutcome out;
    const double before = tree_.node(goal_node_).cost;
    out.cost = before;
    double cost = before;
    for (int sweep = 0; sweep < o_.max_sweeps; ++sweep) {
      const double at_start = cost;
      for (int i = 1; i < m_; ++i) {
        if (deadline_.Expired()) {
          out.timed_out = true;
          return out;
        }
        cost -= Visit(i, &out);
      }
      ++out.sweeps;
      if (!(at_start - cost > o_.min_gain * at_start)) break;
    }
    if (!(cost < before * (1 - 1e-12))) return out;
    out.added = Apply();
    out.cost = tree_.node(goal_node_).cost;
    out.improved = out.added > 0 && out.cost < before;
    return out;
  }

 private:
  // The local cost at node i with velocity v (SegCost estimates; +inf out
  // of the bounds or without a TPBVP).
  double Local(int i, const Eigen::Vector2d& v) {
    s_ = x_[i];
    s_.tail<2>() = v;
    if (!system_.StateWithinBounds(s_)) return kInf;
    const double in = connect_.SegCostFull(x_[i - 1], s_);
    if (!std::isfinite(in)) return kInf;
    double out;
    if (i + 1 < m_) {
      out = connect_.SegCostFull(s_, x_[i + 1]);
    } else if (goal_.full()) {
      out = connect_.SegCostFull(s_, *goal_.state);
    } else {
      one_.col(0) = s_;
      connect_.SegCostPartialBatch(one_, goal_.position, one_cost_);
      out = one_cost_[0];
    }
    return std::isfinite(out) ? in + out : kInf;
  }

  // Steers and checks x_{i-1} -> s and s -> x_{i+1} (the goal target after
  // the last node); the true costs, or false.
  bool Feasible(int i, const StateVector& s, double* in_cost, double* out_cost) {
    TreeNode from;
    from.state = x_[i - 1];
    if (connect_.TryConnect(from, ConnectTarget::Full(s), &scratch_) !=
        ConnectOutcome::kConnected) {
      return false;
    }
    *in_cost = scratch_.cost;
    from.state = s;
    const ConnectTarget next = i + 1 < m_ ? ConnectTarget::Full(x_[i + 1]) : goal_;
    if (connect_.TryConnect(from, next, &scratch_) != ConnectOutcome::kConnected) return false;
    *out_cost = scratch_.cost;
    return true;
  }

  // One node's compass search and feasibility step; returns the path's true
  // cost gain (>= 0).
  double Visit(int i, VelocityDescentOutcome* out) {
    const Eigen::Vector2d v0 = x_[i].tail<2>();
    Eigen::Vector2d v = v0;
    double best = Local(i, v);
    if (!std::isfinite(best)) return 0.0;
    CompassSearch2D(o_.initial_step * std::max(1.0, v.norm()), o_.min_step, o_.max_iterations,
                    best, &v, [&](const CompassCandidates& w, CompassCosts* c) {
                      for (int d = 0; d < 8; ++d) (*c)[d] = Local(i, w.col(d));
                    });
    if (v == v0) return 0.0;
    const double current = edge_cost_[i - 1] + edge_cost_[i];
    StateVector s = x_[i];
    for (int b = 0; b <= o_.backtracks; ++b) {
      s.tail<2>() = b == 0 ? v : Eigen::Vector2d(v0 + (v - v0) * std::ldexp(1.0, -b));
      double in_cost, out_cost;
      if (Feasible(i, s, &in_cost, &out_cost) && in_cost + out_cost < current * (1 - 1e-12)) {
        x_[i] = s;
        edge_cost_[i - 1] = in_cost;
        edge_cost_[i] = out_cost;
        ++out->moved;
        return current - (in_cost + out_cost);
      }
    }
    ++out->rejected;
    return 0.0;
  }

  // The descended path into the tree (see the header); the nodes added, 0
  // when nothing moved or a re-steered edge failed (tree unchanged).
  int64_t Apply() {
    int first = 1;
    while (first < m_ && x_[first] == tree_.node(ids_[first]).state) ++first;
    if (first == m_) return 0;
    std::vector<Edge> edges;  // x_{first-1} -> x_first, ..., x_{m-1} -> goal
    for (int i = first; i <= m_; ++i) {
      TreeNode from;
      from.state = x_[i - 1];
      Edge e;
      const ConnectTarget target = i < m_ ? ConnectTarget::Full(x_[i]) : goal_;
      if (connect_.TryConnect(from, target, &e) != ConnectOutcome::kConnected) return 0;
      edges.push_back(std::move(e));
    }
    int parent = ids_[first - 1];
    int64_t added = 0;
    for (int i = first; i < m_; ++i) {
      parent = tree_.AddChild(system_, parent, std::move(edges[i - first]));
      ++added;
    }
    tree_.MoveLeaf(system_, goal_node_, parent, std::move(edges.back()));
    return added;
  }

  const PlanningProblem& problem_;
  const System& system_;
  const ConnectTarget goal_;
  const VelocityDescentOptions& o_;
  const internal::Deadline& deadline_;
  Connector& connect_;
  Tree& tree_;
  const int goal_node_;
  const std::vector<int> ids_;  // the path's tree nodes, root first, goal last
  int m_ = 0;
  std::vector<StateVector> x_;      // x_0 .. x_{m-1}
  std::vector<double> edge_cost_;   // true cost of x_i -> x_{i+1} (the last: to the goal)
  StateVector s_;
  Edge scratch_;
  Eigen::MatrixXd one_ = Eigen::MatrixXd(4, 1);
  Eigen::VectorXd one_cost_ = Eigen::VectorXd(1);
};

}  // namespace

VelocityDescentOutcome DescendPathVelocities(const PlanningProblem& problem,
                                             const ConnectTarget& goal,
                                             const VelocityDescentOptions& options,
                                             const internal::Deadline& deadline,
                                             Connector* connect, Tree* tree, int goal_node) {
  KINOPLAN_CHECK(problem.steering->supports_full()) << "the velocity descent needs SteerFull";
  KINOPLAN_CHECK(problem.system->state_dim() == 4) << "the velocity descent sets (vx, vy)";
  KINOPLAN_CHECK(goal.goal);
  KINOPLAN_CHECK(goal_node > 0 && goal_node < tree->size());
  KINOPLAN_CHECK(tree->node(goal_node).children.empty()) << "the goal must be a leaf";
  KINOPLAN_CHECK(options.Validate().ok()) << options.Validate().message();
  return Descent(problem, goal, options, deadline, connect, tree, goal_node).Run();
}

}  // namespace kinoplan
