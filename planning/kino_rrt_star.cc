#include "planning/kino_rrt_star.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"
#include "planning/connection_radius.h"
#include "planning/edge_checker.h"
#include "planning/goal_region.h"
#include "planning/neighbor_index.h"
#include "planning/sampler.h"

namespace kinoplan {
namespace {

using internal::ScopedTimer;
using internal::Stopwatch;

constexpr double kImprovement = 1e-9;  // a cost must drop by more than this to count

}  // namespace

absl::Status KinoRrtStarOptions::Validate() const {
  if (max_iterations < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("kino_rrt_star.max_iterations: must be >= 1, got ", max_iterations));
  }
  if (!(radius >= 0) || !std::isfinite(radius)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "kino_rrt_star.radius: must be finite and >= 0 (0 = default), got ", radius));
  }
  if (!(radius_eta > 0) || !std::isfinite(radius_eta)) {
    return absl::InvalidArgumentError(
        absl::StrCat("kino_rrt_star.radius_eta: must be finite and > 0, got ", radius_eta));
  }
  if (!(max_radius > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("kino_rrt_star.max_radius: must be > 0, got ", max_radius));
  }
  if (!(steer_tolerance > 0) || !std::isfinite(steer_tolerance)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "kino_rrt_star.steer_tolerance: must be finite and > 0, got ", steer_tolerance));
  }
  if (!(collision_resolution_s >= 0) || !std::isfinite(collision_resolution_s)) {
    return absl::InvalidArgumentError(
        absl::StrCat("kino_rrt_star.collision_resolution_s: must be finite and >= 0, got ",
                     collision_resolution_s));
  }
  if (max_parent_attempts < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "kino_rrt_star.max_parent_attempts: must be >= 1, got ", max_parent_attempts));
  }
  if (free_area_draws < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("kino_rrt_star.free_area_draws: must be >= 1, got ", free_area_draws));
  }
  return absl::OkStatus();
}

absl::Status KinoRrtStar::ValidateFor(const PlanningProblem& problem) const {
  if (absl::Status s = options_.Validate(); !s.ok()) return s;
  if (!problem.steering->supports_full()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "Kino-RRT* rewires with an exact full-state TPBVP, and the steering of ",
        problem.system->name(), " has none (supports_full() is false)"));
  }
  return absl::OkStatus();
}

void KinoRrtStar::DoSolve(const PlanningProblem& problem, const Termination& termination,
                          PlannerResult* result) {
  Stopwatch watch;
  const System& system = *problem.system;
  Steering& steering = *problem.steering;
  PlannerStats& stats = result->stats;
  Tree& tree = result->tree;
  const int dim = system.state_dim();
  const bool full_goal = problem.goal_state.has_value();

  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }

  const double cap = std::min(options_.max_radius, problem.max_radius);
  const double area = options_.radius > 0
                          ? 0.0
                          : EstimateFreeArea(*problem.collision, options_.free_area_draws);
  auto RadiusFor = [&](int nodes) {
    if (options_.radius > 0) return std::min(options_.radius, cap);
    if (!(area > 0)) return cap;
    return std::min(cap, FmtConnectionRadius(2, std::max(nodes, 2), area, options_.radius_eta));
  };

  tree.AddRoot(system, problem.start);
  NeighborIndex index(problem.collision->workspace_min(), problem.collision->workspace_max(),
                      RadiusFor(options_.max_iterations));
  index.Insert(0, tree.node(0).position);
  int goal = -1;
  std::vector<char> goal_edge_failed(1, 0);  // per node: its edge to the goal is invalid

  PositionSampler sampler(*problem.collision);
  EdgeChecker edges(system, *problem.collision, options_.collision_resolution_s);
  Rng rng(options_.seed);

  std::vector<int> near;
  std::vector<int> order;
  Eigen::MatrixXd cand_states(dim, 64);
  Eigen::VectorXd cand_costs(64);
  Edge edge;

  auto Gather = [&](const std::vector<int>& ids) {
    const int k = static_cast<int>(ids.size());
    if (cand_states.cols() < k) {
      cand_states.resize(dim, 2 * k);
      cand_costs.resize(2 * k);
    }
    for (int j = 0; j < k; ++j) cand_states.col(j) = tree.node(ids[j]).state;
  };
  auto Validate = [&](const Edge& e) {
    ScopedTimer t(&stats.collision_s);
    ++stats.edge_checks;
    const EdgeVerdict v = edges.Check(e.trajectory);
    if (v == EdgeVerdict::kCollision) ++stats.edges_in_collision;
    if (v == EdgeVerdict::kOutOfBounds) ++stats.edges_out_of_bounds;
    return v == EdgeVerdict::kValid;
  };
  auto Radius = [&](const Eigen::Vector2d& p, double rad, std::vector<int>* out) {
    ScopedTimer t(&stats.neighbor_s);
    ++stats.neighbor_queries;
    index.Radius(p, rad, out);
  };

  // Offers the nodes near the goal as its parent (see the header).
  auto ImproveGoal = [&](double rad) {
    Radius(*goal_target, rad, &near);
    near.erase(std::remove_if(near.begin(), near.end(),
                              [&](int i) { return goal_edge_failed[i] || i == goal; }),
               near.end());
    if (near.empty()) return;
    const int k = static_cast<int>(near.size());
    {
      ScopedTimer t(&stats.segcost_s);
      if (full_goal) {
        for (int j = 0; j < k; ++j) {
          cand_costs.resize(std::max<Eigen::Index>(cand_costs.size(), k));
          cand_costs[j] = steering.SegCostFull(tree.node(near[j]).state, *problem.goal_state);
        }
      } else {
        Gather(near);
        steering.SegCostPartialBatch(cand_states.leftCols(k), *goal_target, cand_costs.head(k));
        ++stats.segcost_batches;
      }
      stats.segcost_evaluations += k;
    }
    order.resize(k);
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> total(k);
    for (int j = 0; j < k; ++j) total[j] = tree.node(near[j]).cost + cand_costs[j];
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return total[a] < total[b]; });
    const double current = goal >= 0 ? tree.node(goal).cost
                                     : std::numeric_limits<double>::infinity();
    for (int j : order) {
      if (!(total[j] < current - kImprovement)) return;  // sorted: nothing better follows
      const int x = near[j];
      if (goal >= 0 && tree.node(goal).parent == x) continue;  // its cost already counts
      bool steered;
      {
        ScopedTimer t(&stats.steer_s);
        ++stats.steer_calls;
        steered = full_goal ? steering.SteerFull(tree.node(x).state, *problem.goal_state, &edge)
                            : steering.SteerPartial(tree.node(x).state, *goal_target, &edge);
      }
      if (!steered) {
        ++stats.steer_failures;
        goal_edge_failed[x] = 1;
        continue;
      }
      const double miss = full_goal
                              ? (edge.end_state - *problem.goal_state).cwiseAbs().maxCoeff()
                              : (system.Position(edge.end_state) - *goal_target).norm();
      const double tol = full_goal ? 1e-6 : options_.steer_tolerance;
      const bool in_goal = (system.Position(edge.end_state) - problem.goal_position).norm() <=
                           problem.goal_tolerance;
      if (!(miss <= tol) || !in_goal) {
        ++stats.steer_rejected_error;
        goal_edge_failed[x] = 1;
        continue;
      }
      if (!(tree.node(x).cost + edge.cost < current - kImprovement)) continue;
      if (!Validate(edge)) {
        goal_edge_failed[x] = 1;
        continue;
      }
      ++stats.goal_connections;
      if (goal < 0) {
        goal = tree.AddChild(system, x, std::move(edge));
        goal_edge_failed.push_back(1);  // the goal is never a parent
      } else {
        tree.MoveLeaf(system, goal, x, std::move(edge));
      }
      edge = Edge();
      return;
    }
  };

  double last_logged = std::numeric_limits<double>::infinity();
  double r = RadiusFor(1);
  bool timed_out = false;
  int64_t it = 0;
  for (; it < options_.max_iterations; ++it) {
    if (watch.Seconds() > termination.time_limit_s) {
      timed_out = true;
      break;
    }
    ++stats.samples;
    Eigen::Vector2d p;
    if (!sampler.Sample(&rng, &p)) break;
    result->samples.push_back(p);
    const int nodes = tree.size() - (goal >= 0 ? 1 : 0);
    r = RadiusFor(nodes);
    Radius(p, r, &near);
    if (near.empty()) {
      int nearest;
      {
        ScopedTimer t(&stats.neighbor_s);
        ++stats.neighbor_queries;
        nearest = index.Nearest(p);
      }
      const Eigen::Vector2d q = tree.node(nearest).position;
      p = q + (p - q) * (r / (p - q).norm()) * (1.0 - 1e-9);
      if (!problem.collision->PointFree(p)) continue;
      Radius(p, r, &near);
      if (near.empty()) near.push_back(nearest);
    }
    // Parents in order of cost + SegCost.
    const int k = static_cast<int>(near.size());
    Gather(near);
    {
      ScopedTimer t(&stats.segcost_s);
      steering.SegCostPartialBatch(cand_states.leftCols(k), p, cand_costs.head(k));
      ++stats.segcost_batches;
      stats.segcost_evaluations += k;
    }
    order.resize(k);
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> total(k);
    for (int j = 0; j < k; ++j) total[j] = tree.node(near[j]).cost + cand_costs[j];
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return total[a] < total[b]; });
    int x_new = -1;
    for (int a = 0; a < std::min(k, options_.max_parent_attempts); ++a) {
      const int j = order[a];
      if (!std::isfinite(total[j])) break;
      const int parent = near[j];
      bool steered;
      {
        ScopedTimer t(&stats.steer_s);
        ++stats.steer_calls;
        steered = steering.SteerPartial(tree.node(parent).state, p, &edge);
      }
      if (!steered) {
        ++stats.steer_failures;
        continue;
      }
      if (!((system.Position(edge.end_state) - p).norm() <= options_.steer_tolerance)) {
        ++stats.steer_rejected_error;
        continue;
      }
      if (!Validate(edge)) continue;
      x_new = tree.AddChild(system, parent, std::move(edge));
      edge = Edge();
      goal_edge_failed.push_back(0);
      index.Insert(x_new, tree.node(x_new).position);
      break;
    }
    if (x_new < 0) continue;

    // Rewire the nodes near x_new through it.
    Radius(tree.node(x_new).position, r, &near);
    for (int q : near) {
      if (q == 0 || q == x_new || q == tree.node(x_new).parent) continue;
      double sc;
      {
        ScopedTimer t(&stats.segcost_s);
        ++stats.segcost_evaluations;
        sc = steering.SegCostFull(tree.node(x_new).state, tree.node(q).state);
      }
      if (!(tree.node(x_new).cost + sc < tree.node(q).cost - kImprovement)) continue;
      bool steered;
      {
        ScopedTimer t(&stats.steer_s);
        ++stats.steer_calls;
        steered = steering.SteerFull(tree.node(x_new).state, tree.node(q).state, &edge);
      }
      if (!steered) {
        ++stats.steer_failures;
        continue;
      }
      if (!((edge.end_state - tree.node(q).state).cwiseAbs().maxCoeff() <= 1e-6)) {
        ++stats.steer_rejected_error;
        continue;
      }
      if (!(tree.node(x_new).cost + edge.cost < tree.node(q).cost - kImprovement)) continue;
      if (!Validate(edge)) continue;
      tree.Reparent(system, q, x_new, std::move(edge));
      edge = Edge();
      ++stats.rewires;
    }

    ImproveGoal(r);
    if (goal >= 0 && tree.node(goal).cost < last_logged) {
      last_logged = tree.node(goal).cost;
      result->anytime.push_back({watch.Seconds(), it + 1, last_logged});
    }
  }
  result->radius = r;
  if (goal >= 0) {
    result->status = PlannerStatus::kSolved;
    result->goal_node = goal;
    result->message = absl::StrFormat(
        "solved: cost %.6g after %d iterations (%d improvements), %d nodes, %d rewires",
        tree.node(goal).cost, it, result->anytime.size(), tree.size(), stats.rewires);
  } else if (timed_out) {
    result->status = PlannerStatus::kTimedOut;
    result->message = absl::StrFormat("time limit %.3g s reached after %d iterations, goal not reached",
                                      termination.time_limit_s, it);
  } else {
    result->status = PlannerStatus::kNoSolution;
    result->message = absl::StrFormat(
        "%d iterations (%d nodes) did not reach the goal", it, tree.size());
  }
}

}  // namespace kinoplan
