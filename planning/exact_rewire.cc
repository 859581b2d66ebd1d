#include "planning/exact_rewire.h"

#include <cmath>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "base/check.h"

namespace kinoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Kind : char {
  kTree,   // the tree's own edge into `to` (from its parent)
  kSteer,  // estimated by SegCost; steered and checked when popped
  kKnown,  // steered and checked, true cost (edge in the pool)
};

struct Entry {
  double f;   // g + c + h(to)
  double g;   // g(from) + c
  int to;
  int from;
  Kind kind;
  int slot;   // kKnown: index into the edge pool
  bool operator>(const Entry& o) const {
    return std::tie(f, to, from, kind) > std::tie(o.f, o.to, o.from, o.kind);
  }
};

// How a settled node was reached.
struct Arrival {
  int from = -1;
  bool tree_edge = false;  // the tree's own edge (nothing to apply)
  Edge edge;               // otherwise the steered edge
};

class Search {
 public:
  Search(const PlanningProblem& problem, const ConnectTarget& goal, double radius,
         double cost_bound, const internal::Deadline& deadline, Connector* connect,
         PlannerStats* stats, Tree* tree, int goal_node, bool path_only)
      : problem_(problem),
        goal_(goal),
        radius_(radius),
        bound_(cost_bound),
        deadline_(deadline),
        connect_(*connect),
        tree_(*tree),
        goal_node_(goal_node),
        index_(*problem.collision, radius, stats),
        h_(tree->size(), 0.0),
        g_(tree->size(), kInf),
        settled_(tree->size(), 0),
        allowed_(tree->size(), path_only ? 0 : 1),
        arrival_(tree->size()) {
    if (path_only) {
      for (int v = goal_node; v >= 0; v = tree->node(v).parent) allowed_[v] = 1;
    }
  }

  ExactRewireOutcome Run() {
    ExactRewireOutcome out;
    const double before = tree_.node(goal_node_).cost;
    const int n = tree_.size();
    // h(v) = SegCost(v, goal target); the goal edge from u costs h(u).
    if (goal_.full()) {
      for (int i = 0; i < n; ++i) h_[i] = connect_.SegCostFull(tree_.node(i).state, *goal_.state);
    } else {
      Eigen::MatrixXd states(problem_.system->state_dim(), n);
      for (int i = 0; i < n; ++i) states.col(i) = tree_.node(i).state;
      Eigen::VectorXd costs(n);
      connect_.SegCostPartialBatch(states, goal_.position, costs);
      for (int i = 0; i < n; ++i) h_[i] = costs[i];
    }
    h_[goal_node_] = 0.0;
    for (int i = 0; i < n; ++i) {
      if (i != goal_node_ && allowed_[i]) index_.Insert(i, tree_.node(i).position);
    }
    Settle(0, 0.0, Arrival{});
    Edge edge;
    while (!heap_.empty()) {
      if (deadline_.Expired()) {
        out.timed_out = true;
        break;
      }
      Entry e = heap_.top();
      heap_.pop();
      if (settled_[e.to]) continue;
      Arrival a;
      a.from = e.from;
      if (e.kind == Kind::kTree) {
        a.tree_edge = true;
      } else if (e.kind == Kind::kKnown) {
        a.edge = std::move(pool_[e.slot]);
      } else {
        const ConnectTarget target =
            e.to == goal_node_ ? goal_ : ConnectTarget::Full(tree_.node(e.to).state);
        if (connect_.TryConnect(tree_.node(e.from), target, &edge) != ConnectOutcome::kConnected) {
          continue;
        }
        const double g = g_[e.from] + edge.cost;
        if (g > e.g * (1 + 1e-9) + 1e-12) {  // SegCost underestimated: queue the true cost
          if (g + h_[e.to] < bound_) {
            pool_.push_back(std::move(edge));
            heap_.push({g + h_[e.to], g, e.to, e.from, Kind::kKnown,
                        static_cast<int>(pool_.size()) - 1});
          }
          edge = Edge();
          continue;
        }
        e.g = g;
        a.edge = std::move(edge);
        edge = Edge();
      }
      ++out.settled;
      if (e.to == goal_node_) {
        Settle(e.to, e.g, std::move(a));
        out.reparented = Apply();
        break;
      }
      Settle(e.to, e.g, std::move(a));
    }
    out.cost = tree_.node(goal_node_).cost;
    out.improved = out.cost < before;
    return out;
  }

 private:
  void Push(double g_to, int from, int to, Kind kind) {
    const double f = g_to + h_[to];
    if (!(f < bound_)) return;
    heap_.push({f, g_to, to, from, kind, -1});
  }

  void Settle(int u, double g, Arrival a) {
    settled_[u] = 1;
    g_[u] = g;
    arrival_[u] = std::move(a);
    if (u == goal_node_) return;
    const TreeNode& node = tree_.node(u);
    for (int c : node.children) {
      if (!settled_[c] && allowed_[c]) Push(g + tree_.node(c).edge.cost, u, c, Kind::kTree);
    }
    index_.Radius(node.position, radius_, &near_);
    for (int w : near_) {
      if (w == u || settled_[w]) continue;
      const double c = connect_.SegCostFull(node.state, tree_.node(w).state);
      if (std::isfinite(c)) Push(g + c, u, w, Kind::kSteer);
    }
    if (std::isfinite(h_[u])) Push(g + h_[u], u, goal_node_, Kind::kSteer);
  }

  // The found path into the tree; returns the number of nodes given a new edge.
  int64_t Apply() {
    std::vector<int> path;
    for (int v = goal_node_; v != 0; v = arrival_[v].from) path.push_back(v);
    int64_t changed = 0;
    const System& system = *problem_.system;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      Arrival& a = arrival_[*it];
      if (a.tree_edge) continue;
      ++changed;
      if (*it == goal_node_) {
        tree_.MoveLeaf(system, *it, a.from, std::move(a.edge));
      } else {
        tree_.Reparent(system, *it, a.from, std::move(a.edge));
      }
    }
    return changed;
  }

  const PlanningProblem& problem_;
  const ConnectTarget goal_;
  const double radius_, bound_;
  const internal::Deadline& deadline_;
  Connector& connect_;
  Tree& tree_;
  const int goal_node_;
  CountedNeighborIndex index_;
  std::vector<double> h_, g_;
  std::vector<char> settled_;
  std::vector<char> allowed_;  // nodes in the graph (path_only: the solution path's)
  std::vector<Arrival> arrival_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::vector<Edge> pool_;
  std::vector<int> near_;
};

}  // namespace

ExactRewireOutcome ExactRewire(const PlanningProblem& problem, const ConnectTarget& goal,
                               double radius, double cost_bound,
                               const internal::Deadline& deadline, Connector* connect,
                               PlannerStats* stats, Tree* tree, int goal_node,
                               bool path_only) {
  KINOPLAN_CHECK(problem.steering->supports_full()) << "the exact rewire needs SteerFull";
  KINOPLAN_CHECK(radius > 0);
  KINOPLAN_CHECK(goal.goal);
  KINOPLAN_CHECK(goal_node > 0 && goal_node < tree->size());
  KINOPLAN_CHECK(tree->node(goal_node).children.empty()) << "the goal must be a leaf";
  return Search(problem, goal, radius, cost_bound, deadline, connect, stats, tree, goal_node,
                path_only)
      .Run();
}

}  // namespace kinoplan
