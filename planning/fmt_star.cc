#include "planning/fmt_star.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <queue>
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

enum class Status : char { kUnvisited, kOpen, kClosed };

constexpr int kStartId = 0;
constexpr int kGoalId = 1;

}  // namespace

absl::Status FmtStarOptions::Validate() const {
  if (num_samples < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.num_samples: must be >= 1, got ", num_samples));
  }
  if (!(radius >= 0) || !std::isfinite(radius)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.radius: must be finite and >= 0 (0 = default), got ", radius));
  }
  if (!(radius_eta > 0) || !std::isfinite(radius_eta)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.radius_eta: must be finite and > 0, got ", radius_eta));
  }
  if (!(max_radius > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.max_radius: must be > 0, got ", max_radius));
  }
  if (!(steer_tolerance > 0) || !std::isfinite(steer_tolerance)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.steer_tolerance: must be finite and > 0, got ", steer_tolerance));
  }
  if (!(collision_resolution_s >= 0) || !std::isfinite(collision_resolution_s)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "fmt_star.collision_resolution_s: must be finite and >= 0, got ", collision_resolution_s));
  }
  if (free_area_draws < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_star.free_area_draws: must be >= 1, got ", free_area_draws));
  }
  return absl::OkStatus();
}

absl::Status FmtStar::ValidateFor(const PlanningProblem& problem) const {
  if (absl::Status s = options_.Validate(); !s.ok()) return s;
  if (!problem.steering->supports_full()) {
    if (options_.sample_space == FmtStarOptions::SampleSpace::kFull) {
      return absl::InvalidArgumentError(absl::StrCat(
          "kinodynamic FMT* needs a full-state TPBVP steering, and the steering of ",
          problem.system->name(), " has none (supports_full() is false)"));
    }
    if (problem.goal_state.has_value()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "problem.goal_state: reaching a full goal state needs a full-state TPBVP steering, "
          "and the steering of ",
          problem.system->name(), " has none (supports_full() is false)"));
    }
  }
  return absl::OkStatus();
}

void FmtStar::DoSolve(const PlanningProblem& problem, const Termination& termination,
                      PlannerResult* result) {
  Stopwatch watch;
  const System& system = *problem.system;
  Steering& steering = *problem.steering;
  PlannerStats& stats = result->stats;
  const bool full_samples = options_.sample_space == FmtStarOptions::SampleSpace::kFull;
  const int dim = system.state_dim();

  // Samples: 0 = start, 1 = goal, 2.. = drawn.
  const int n = options_.num_samples;
  std::vector<Eigen::Vector2d> pos;
  std::vector<StateVector> target;  // full target state (only where is_full)
  std::vector<char> is_full;
  pos.reserve(n + 2);
  target.reserve(n + 2);
  is_full.reserve(n + 2);
  pos.push_back(system.Position(problem.start));
  target.push_back(problem.start);
  is_full.push_back(1);
  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }
  pos.push_back(*goal_target);
  target.push_back(problem.goal_state.value_or(StateVector()));
  is_full.push_back(problem.goal_state.has_value());

  Rng rng(options_.seed);
  {
    PositionSampler positions(*problem.collision);
    FullStateSampler states(problem);
    for (int k = 0; k < n; ++k) {
      if ((k & 255) == 255 && watch.Seconds() > termination.time_limit_s) {
        result->status = PlannerStatus::kTimedOut;
        result->message = absl::StrFormat("time limit %.3g s reached while sampling (%d of %d)",
                                          termination.time_limit_s, k, n);
        return;
      }
      StateVector x;
      Eigen::Vector2d p;
      bool ok;
      if (full_samples) {
        ok = states.Sample(&rng, &x);
        if (ok) p = system.Position(x);
      } else {
        ok = positions.Sample(&rng, &p);
      }
      if (!ok) {
        result->status = PlannerStatus::kNoSolution;
        result->message = "could not sample a free position: the workspace is (almost) full";
        return;
      }
      pos.push_back(p);
      target.push_back(full_samples ? x : StateVector());
      is_full.push_back(full_samples);
    }
  }
  stats.samples = n;
  result->samples.assign(pos.begin() + 2, pos.end());

  const double cap = std::min(options_.max_radius, problem.max_radius);
  double r = options_.radius;
  if (r == 0.0) {
    const double area = EstimateFreeArea(*problem.collision, options_.free_area_draws);
    r = area > 0 ? FmtConnectionRadius(2, std::max(n, 2), area, options_.radius_eta) : cap;
  }
  r = std::min(r, cap);
  result->radius = r;

  const int total = static_cast<int>(pos.size());
  NeighborIndex index(problem.collision->workspace_min(), problem.collision->workspace_max(), r);
  for (int i = 0; i < total; ++i) index.Insert(i, pos[i]);

  std::vector<std::vector<int>> near(total);
  std::vector<char> near_done(total, 0);
  auto Near = [&](int i) -> const std::vector<int>& {
    if (!near_done[i]) {
      ScopedTimer t(&stats.neighbor_s);
      ++stats.neighbor_queries;
      index.Radius(pos[i], r, &near[i]);
      near_done[i] = 1;
    }
    return near[i];
  };

  std::vector<Status> status(total, Status::kUnvisited);
  std::vector<int> node_of(total, -1);
  Tree& tree = result->tree;
  node_of[kStartId] = tree.AddRoot(system, problem.start);
  status[kStartId] = Status::kOpen;

  // Open set: least cost-to-come first, ties by sample id (deterministic).
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;

  EdgeChecker edges(system, *problem.collision, options_.collision_resolution_s);
  Eigen::MatrixXd cand_states(dim, 64);
  Eigen::VectorXd cand_costs(64);
  std::vector<int> cand;
  std::vector<int> new_open;
  Edge edge;

  int z = kStartId;
  int64_t expansions = 0;
  while (true) {
    if (watch.Seconds() > termination.time_limit_s) {
      result->status = PlannerStatus::kTimedOut;
      result->message = absl::StrFormat(
          "time limit %.3g s reached after %d expansions, goal not reached",
          termination.time_limit_s, expansions);
      return;
    }
    ++expansions;
    new_open.clear();
    for (int y : Near(z)) {
      if (status[y] != Status::kUnvisited) continue;
      // Candidate parents: open nodes near y.
      cand.clear();
      for (int x : Near(y)) {
        if (status[x] == Status::kOpen) cand.push_back(x);
      }
      if (cand.empty()) continue;  // cannot happen for y near z (z is open), kept for safety
      const int k = static_cast<int>(cand.size());
      if (cand_states.cols() < k) {
        cand_states.resize(dim, 2 * k);
        cand_costs.resize(2 * k);
      }
      {
        ScopedTimer t(&stats.segcost_s);
        if (is_full[y]) {
          for (int j = 0; j < k; ++j) {
            cand_costs[j] = steering.SegCostFull(tree.node(node_of[cand[j]]).state, target[y]);
          }
        } else {
          for (int j = 0; j < k; ++j) cand_states.col(j) = tree.node(node_of[cand[j]]).state;
          steering.SegCostPartialBatch(cand_states.leftCols(k), pos[y], cand_costs.head(k));
          ++stats.segcost_batches;
        }
        stats.segcost_evaluations += k;
      }
      int best = -1;
      double best_cost = std::numeric_limits<double>::infinity();
      for (int j = 0; j < k; ++j) {
        const double c = tree.node(node_of[cand[j]]).cost + cand_costs[j];
        if (c < best_cost) {  // strict: the smallest sample id wins ties
          best_cost = c;
          best = cand[j];
        }
      }
      if (best < 0) continue;  // every SegCost infinite: y not steerable from here
      const StateVector& from = tree.node(node_of[best]).state;
      bool steered;
      {
        ScopedTimer t(&stats.steer_s);
        ++stats.steer_calls;
        steered = is_full[y] ? steering.SteerFull(from, target[y], &edge)
                             : steering.SteerPartial(from, pos[y], &edge);
      }
      if (!steered) {
        ++stats.steer_failures;
        continue;
      }
      const double tolerance = is_full[y] ? 1e-6 : options_.steer_tolerance;
      const double miss = is_full[y]
                              ? (edge.end_state - target[y]).cwiseAbs().maxCoeff()
                              : (system.Position(edge.end_state) - pos[y]).norm();
      const bool in_goal =
          y != kGoalId ||
          (system.Position(edge.end_state) - problem.goal_position).norm() <= problem.goal_tolerance;
      if (!(miss <= tolerance) || !in_goal) {
        ++stats.steer_rejected_error;
        continue;
      }
      EdgeVerdict verdict;
      {
        ScopedTimer t(&stats.collision_s);
        ++stats.edge_checks;
        verdict = edges.Check(edge.trajectory);
      }
      if (verdict != EdgeVerdict::kValid) {
        ++(verdict == EdgeVerdict::kCollision ? stats.edges_in_collision
                                              : stats.edges_out_of_bounds);
        continue;
      }
      node_of[y] = tree.AddChild(system, node_of[best], std::move(edge));
      edge = Edge();
      new_open.push_back(y);
      if (y == kGoalId) {
        ++stats.goal_connections;
        result->goal_node = node_of[y];
        result->status = PlannerStatus::kSolved;
        result->anytime.push_back({watch.Seconds(), expansions, tree.node(node_of[y]).cost});
        result->message = absl::StrFormat(
            "solved: cost %.6g, %d nodes, %d expansions, r = %.4g", tree.node(node_of[y]).cost,
            tree.size(), expansions, r);
        return;
      }
    }
    for (int y : new_open) {
      status[y] = Status::kOpen;
      open.push({tree.node(node_of[y]).cost, y});
    }
    status[z] = Status::kClosed;
    // Every node is pushed once, when it opens, and popped once, when it
    // becomes z: the heap holds exactly the open nodes.
    if (open.empty()) {
      result->status = PlannerStatus::kNoSolution;
      result->message = absl::StrFormat(
          "the open set emptied after %d expansions (%d of %d samples reached, "
          "r = %.4g); the goal is unreachable at this sampling",
          expansions, tree.size() - 1, n, r);
      return;
    }
    z = open.top().second;
    open.pop();
  }
}

}  // namespace kinoplan
