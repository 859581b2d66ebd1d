#include "planning/exact_rewire.h"

#include <cmath>
#include <deque>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "base/check.h"
#include "planning/compass_search.h"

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
         PlannerStats* stats, Tree* tree, int goal_node, bool path_only, bool through_states,
         const RewireMilestone* milestone)
      : problem_(problem),
        milestone_(milestone),
        goal_(goal),
        radius_(radius),
        bound_(cost_bound),
        deadline_(deadline),
        connect_(*connect),
        tree_(*tree),
        goal_node_(goal_node),
        tree_size_(tree->size()),
        through_states_(through_states),
        index_(*problem.collision, radius, stats),
        h_(tree->size(), 0.0),
        g_(tree->size(), kInf),
        settled_(tree->size(), 0),
        allowed_(tree->size(), path_only ? 0 : 1),
        arrival_(tree->size()) {
    has_clone_.assign(tree->size(), 0);
    // Through states set the velocity: the double integrator's (x, y, vx, vy).
    KINOPLAN_CHECK(!through_states || problem.system->state_dim() == 4);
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
    int64_t pops = 0;
    while (!heap_.empty()) {
      if (deadline_.Expired()) {
        out.timed_out = true;
        break;
      }
      deadline_.Progress("rewiring", ++pops, 0);
      if (milestone_ != nullptr && deadline_.elapsed_s() > milestone_->at_s) {
        milestone_->fn();
        milestone_ = nullptr;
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
            e.to == goal_node_ ? goal_ : ConnectTarget::Full(V(e.to).state);
        if (connect_.TryConnect(V(e.from), target, &edge) != ConnectOutcome::kConnected) {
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
    const TreeNode& node = V(u);  // clones_ is a deque: stays valid when it grows
    for (int c : node.children) {
      if (!settled_[c] && allowed_[c]) Push(g + tree_.node(c).edge.cost, u, c, Kind::kTree);
    }
    index_.Radius(node.position, radius_, &near_);
    for (int w : near_) {
      if (w == u || settled_[w]) continue;
      const double c = connect_.SegCostFull(node.state, V(w).state);
      if (std::isfinite(c)) Push(g + c, u, w, Kind::kSteer);
      if (through_states_ && w < tree_size_ && !has_clone_[w]) AddThroughState(u, w);
    }
    if (std::isfinite(h_[u])) Push(g + h_[u], u, goal_node_, Kind::kSteer);
  }

  // Vertex i: a tree node, or (i >= tree_size_) a through state.
  const TreeNode& V(int i) const {
    return i < tree_size_ ? tree_.node(i) : clones_[i - tree_size_];
  }

  // ThroughCosts: for the velocities vs.col(k) at position p from state
  // `from`: the TPBVP from -> (p, v) plus the obstacle-free cost-to-go of
  // (p, v) (SegCost to the goal target); +inf out of the state bounds.
  void ThroughCosts(const StateVector& from, const Eigen::Vector2d& p,
                    const Eigen::Matrix<double, 2, Eigen::Dynamic>& vs, Eigen::VectorXd* costs) {
    const int k = static_cast<int>(vs.cols());
    through_x_.resize(4, k);
    through_x_.topRows(2).colwise() = p;
    through_x_.bottomRows(2) = vs;
    costs->resize(k);
    if (goal_.full()) {
      for (int i = 0; i < k; ++i) {
        through_s_ = through_x_.col(i);
        (*costs)[i] = connect_.SegCostFull(through_s_, *goal_.state);
      }
    } else {
      connect_.SegCostPartialBatch(through_x_, goal_.position, *costs);
    }
    for (int i = 0; i < k; ++i) {
      through_s_ = through_x_.col(i);
      if (!problem_.system->StateWithinBounds(through_s_)) {
        (*costs)[i] = kInf;
        continue;
      }
      (*costs)[i] += connect_.SegCostFull(from, through_s_);
      if (!std::isfinite((*costs)[i])) (*costs)[i] = kInf;
    }
  }

  // Deviation 5 of fmt_pff.h: a second state at tree node w's position, its
  // velocity the one that minimises ThroughCosts from u (the first settled
  // vertex near w), by a compass search from w's own velocity (8 directions;
  // the step doubled after a move, quartered when no direction improves,
  // down to 0.05 m/s). Kept (a new vertex, in the index, edge u -> it
  // pushed) when it passes cheaper than w's state.
  void AddThroughState(int u, int w) {
    has_clone_[w] = 1;
    const StateVector& from = V(u).state;
    const Eigen::Vector2d p = tree_.node(w).position;
    Eigen::Vector2d v = tree_.node(w).state.tail<2>();
    Eigen::Matrix<double, 2, Eigen::Dynamic> vs(2, 1);
    vs.col(0) = v;
    ThroughCosts(from, p, vs, &through_c_);
    double best = through_c_[0];
    if (!std::isfinite(best)) return;
    const double start_cost = best;
    vs.resize(2, 8);
    best = CompassSearch2D(0.5 * std::max(1.0, v.norm()), 0.05, 40, best, &v,
                           [&](const CompassCandidates& cand, CompassCosts* c) {
                             vs = cand;
                             ThroughCosts(from, p, vs, &through_c_);
                             *c = through_c_;
                           });
    StateVector x = tree_.node(w).state;
    x.tail<2>() = v;
    if (!(best < start_cost * (1 - 1e-6))) return;
    const double c = connect_.SegCostFull(from, x);
    if (!std::isfinite(c)) return;
    TreeNode clone;
    clone.state = x;
    clone.position = tree_.node(w).position;
    clones_.push_back(std::move(clone));
    const int id = tree_size_ + static_cast<int>(clones_.size()) - 1;
    h_.push_back(best - c);
    g_.push_back(kInf);
    settled_.push_back(0);
    allowed_.push_back(1);
    arrival_.emplace_back();
    index_.Insert(id, clones_.back().position);
    Push(g_[u] + c, u, id, Kind::kSteer);
  }

  // The found path into the tree; returns the number of nodes given a new edge.
  int64_t Apply() {
    std::vector<int> path;
    for (int v = goal_node_; v != 0; v = arrival_[v].from) path.push_back(v);
    int64_t changed = 0;
    const System& system = *problem_.system;
    std::vector<int> in_tree;  // vertex -> tree node (through states get one here)
    auto tree_id = [&](int v) {
      return v < tree_size_ ? v : in_tree[v - tree_size_];
    };
    in_tree.assign(clones_.size(), -1);
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      Arrival& a = arrival_[*it];
      if (a.tree_edge) continue;
      ++changed;
      const int parent = tree_id(a.from);
      if (*it >= tree_size_) {
        in_tree[*it - tree_size_] = tree_.AddChild(system, parent, std::move(a.edge));
      } else if (*it == goal_node_) {
        tree_.MoveLeaf(system, *it, parent, std::move(a.edge));
      } else {
        tree_.Reparent(system, *it, parent, std::move(a.edge));
      }
    }
    return changed;
  }

  const PlanningProblem& problem_;
  const RewireMilestone* milestone_;  // nullptr once called
  const ConnectTarget goal_;
  const double radius_, bound_;
  const internal::Deadline& deadline_;
  Connector& connect_;
  Tree& tree_;
  const int goal_node_;
  const int tree_size_;  // vertices >= tree_size_ are through states
  const bool through_states_;
  std::deque<TreeNode> clones_;       // the through states (deviation 5)
  std::vector<char> has_clone_;       // tree node -> its through state was tried
  CountedNeighborIndex index_;
  std::vector<double> h_, g_;
  std::vector<char> settled_;
  std::vector<char> allowed_;  // nodes in the graph (path_only: the solution path's)
  std::vector<Arrival> arrival_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::vector<Edge> pool_;
  std::vector<int> near_;
  Eigen::Matrix<double, 4, Eigen::Dynamic> through_x_;  // ThroughCosts scratch
  StateVector through_s_;
  Eigen::VectorXd through_c_;
};

}  // namespace

ExactRewireOutcome ExactRewire(const PlanningProblem& problem, const ConnectTarget& goal,
                               double radius, double cost_bound,
                               const internal::Deadline& deadline, Connector* connect,
                               PlannerStats* stats, Tree* tree, int goal_node,
                               bool path_only, bool through_states,
                               const RewireMilestone* milestone) {
  KINOPLAN_CHECK(problem.steering->supports_full()) << "the exact rewire needs SteerFull";
  KINOPLAN_CHECK(radius > 0);
  KINOPLAN_CHECK(goal.goal);
  KINOPLAN_CHECK(goal_node > 0 && goal_node < tree->size());
  KINOPLAN_CHECK(tree->node(goal_node).children.empty()) << "the goal must be a leaf";
  return Search(problem, goal, radius, cost_bound, deadline, connect, stats, tree, goal_node,
                path_only, through_states, milestone)
      .Run();
}

}  // namespace kinoplan
