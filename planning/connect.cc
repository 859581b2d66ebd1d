#include "planning/connect.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "base/check.h"

namespace kinoplan {

using internal::ScopedTimer;

Connector::Connector(const PlanningProblem& problem, double steer_tolerance,
                     double collision_resolution_s, PlannerStats* stats)
    : problem_(problem),
      system_(*problem.system),
      steering_(*problem.steering),
      edges_(*problem.system, *problem.collision, collision_resolution_s),
      steer_tolerance_(steer_tolerance),
      stats_(stats) {
  KINOPLAN_CHECK(stats != nullptr);
}

double Connector::SegCostFull(const StateVector& from, const StateVector& to) {
  ScopedTimer t(&stats_->segcost_s);
  ++stats_->segcost_evaluations;
  return steering_.SegCostFull(from, to);
}

void Connector::SegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                                    const Eigen::Vector2d& to,
                                    Eigen::Ref<Eigen::VectorXd> costs) {
  ScopedTimer t(&stats_->segcost_s);
  ++stats_->segcost_batches;
  stats_->segcost_evaluations += from.cols();
  steering_.SegCostPartialBatch(from, to, costs);
}

bool Connector::EndsAt(const Edge& edge, const ConnectTarget& target) const {
  const bool at_target =
      target.full()
          ? (edge.end_state - *target.state).cwiseAbs().maxCoeff() <= kFullSteerTolerance
          : (system_.Position(edge.end_state) - target.position).norm() <= steer_tolerance_;
  const bool in_goal = !target.goal || (system_.Position(edge.end_state) -
                                        problem_.goal_position).norm() <= problem_.goal_tolerance;
  return at_target && in_goal;
}

ConnectOutcome Connector::TryConnect(const TreeNode& from, const ConnectTarget& target,
                                     Edge* edge, std::optional<double> cost_below) {
  bool steered;
  {
    ScopedTimer t(&stats_->steer_s);
    ++stats_->steer_calls;
    steered = target.full() ? steering_.SteerFull(from.state, *target.state, edge)
                            : steering_.SteerPartial(from.state, target.position, edge);
  }
  if (!steered) {
    ++stats_->steer_failures;
    return ConnectOutcome::kSteerFailed;
  }
  if (!EndsAt(*edge, target)) {
    ++stats_->steer_rejected_error;
    return ConnectOutcome::kMissedTarget;
  }
  if (cost_below && !(from.cost + edge->cost < *cost_below)) return ConnectOutcome::kNotCheaper;
  EdgeVerdict verdict;
  {
    ScopedTimer t(&stats_->collision_s);
    ++stats_->edge_checks;
    verdict = edges_.Check(edge->trajectory);
  }
  switch (verdict) {
    case EdgeVerdict::kValid:
      return ConnectOutcome::kConnected;
    case EdgeVerdict::kCollision:
      ++stats_->edges_in_collision;
      return ConnectOutcome::kInCollision;
    case EdgeVerdict::kOutOfBounds:
      ++stats_->edges_out_of_bounds;
      return ConnectOutcome::kOutOfBounds;
  }
  KINOPLAN_CHECK(false) << "unknown edge verdict";
  return ConnectOutcome::kOutOfBounds;
}

ParentRanking::ParentRanking(int state_dim) : dim_(state_dim), states_(state_dim, 64), costs_(64) {}

void ParentRanking::Rank(const Tree& tree, const std::vector<int>& nodes,
                         const ConnectTarget& target, Connector* connect) {
  nodes_ = nodes;
  const int k = size();
  if (costs_.size() < k) {
    states_.resize(dim_, 2 * k);
    costs_.resize(2 * k);
  }
  if (target.full()) {
    for (int j = 0; j < k; ++j) {
      costs_[j] = connect->SegCostFull(tree.node(nodes_[j]).state, *target.state);
    }
  } else if (k > 0) {
    for (int j = 0; j < k; ++j) states_.col(j) = tree.node(nodes_[j]).state;
    connect->SegCostPartialBatch(states_.leftCols(k), target.position, costs_.head(k));
  }
  totals_.resize(k);
  for (int j = 0; j < k; ++j) totals_[j] = tree.node(nodes_[j]).cost + costs_[j];
}

int ParentRanking::Best() const {
  int best = -1;
  double best_total = std::numeric_limits<double>::infinity();
  for (int j = 0; j < size(); ++j) {
    if (totals_[j] < best_total) {  // strict: the first of equal totals wins
      best_total = totals_[j];
      best = j;
    }
  }
  return best;
}

const std::vector<int>& ParentRanking::Sorted() {
  order_.resize(size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [this](int a, int b) { return totals_[a] < totals_[b]; });
  return order_;
}

void CountedNeighborIndex::Radius(const Eigen::Vector2d& query, double r,
                                  std::vector<int>* out) {
  ScopedTimer t(&stats_->neighbor_s);
  ++stats_->neighbor_queries;
  index_.Radius(query, r, out);
}

void CountedNeighborIndex::Regrid(double cell_size) {
  ScopedTimer t(&stats_->neighbor_s);
  index_.Regrid(cell_size);
}

int CountedNeighborIndex::Nearest(const Eigen::Vector2d& query) {
  ScopedTimer t(&stats_->neighbor_s);
  ++stats_->neighbor_queries;
  return index_.Nearest(query);
}

}  // namespace kinoplan
