#include "planning/kino_rrt_star.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"
#include "planning/connect.h"
#include "planning/connection_radius.h"
#include "planning/goal_region.h"
#include "planning/sampler.h"

namespace kinoplan {
namespace {

using internal::Deadline;

constexpr double kImprovement = 1e-9;  // a cost must drop by more than this to count

// One Kino-RRT* run: the tree, its neighbour index and the goal leaf as
// members, one iteration's steps (sample, near set, choose parent, rewire,
// improve the goal) as methods.
class RrtSearch {
 public:
  RrtSearch(const KinoRrtStarOptions& options, const PlanningProblem& problem,
            const Eigen::Vector2d& goal_target, const Deadline& deadline, PlannerResult* result)
      : options_(options),
        problem_(problem),
        system_(*problem.system),
        goal_target_(goal_target),
        deadline_(deadline),
        result_(result),
        tree_(result->tree),
        radius_(*problem.collision, options.radius, options.radius_eta,
                std::min(options.max_radius, problem.max_radius), options.free_area_draws,
                problem.FreeArea(options.free_area_draws)),
        index_(*problem.collision, radius_.Radius(1), &result->stats),
        connect_(problem, options.steer_tolerance, options.collision_resolution_s,
                 &result->stats),
        parents_(system_.state_dim()),
        sampler_(*problem.collision),
        rng_(options.seed) {}

  void Run() {
    tree_.AddRoot(system_, problem_.start);
    index_.Insert(0, tree_.node(0).position);
    double r = radius_.Radius(1);
    bool timed_out = false;
    int64_t it = 0;
    for (; it < options_.max_iterations; ++it) {
      if (deadline_.Expired()) {
        timed_out = true;
        break;
      }
      deadline_.Progress("iterating", it, options_.max_iterations);
      ++result_->stats.samples;
      Eigen::Vector2d p;
      if (!sampler_.Sample(&rng_, &p)) break;
      result_->samples.push_back(p);
      r = radius_.Radius(tree_.size() - (goal_ >= 0 ? 1 : 0));
      if (!NearSet(r, &p)) continue;
      const int x_new = ChooseParent(p);
      if (x_new < 0) continue;
      Rewire(x_new, r);
      ImproveGoal(r);
      if (goal_ >= 0 && tree_.node(goal_).cost < last_logged_) {
        last_logged_ = tree_.node(goal_).cost;
        result_->anytime.push_back({deadline_.elapsed_s(), it + 1, last_logged_});
      }
    }
    result_->radius = r;
    Finish(it, timed_out);
  }

 private:
  // near_ = nodes within r of p; if none, p is pulled to distance r of the
  // nearest node (the RRT steer-towards) and near_ = the nodes near it (at
  // least that nearest one). False when the pulled p is in collision.
  bool NearSet(double r, Eigen::Vector2d* p) {
    index_.Radius(*p, r, &near_);
    if (!near_.empty()) return true;
    const int nearest = index_.Nearest(*p);
    const Eigen::Vector2d q = tree_.node(nearest).position;
    *p = q + (*p - q) * (r / (*p - q).norm()) * (1.0 - 1e-9);
    if (!problem_.collision->PointFree(*p)) return false;
    index_.Radius(*p, r, &near_);
    if (near_.empty()) near_.push_back(nearest);
    return true;
  }

  // The near nodes in order of cost + SegCostPartial; the first of the best
  // max_parent_attempts whose PFF edge connects gives x_new (-1: none).
  int ChooseParent(const Eigen::Vector2d& p) {
    const ConnectTarget target = ConnectTarget::Partial(p);
    parents_.Rank(tree_, near_, target, &connect_);
    const std::vector<int>& order = parents_.Sorted();
    for (int a = 0; a < std::min(parents_.size(), options_.max_parent_attempts); ++a) {
      const int j = order[a];
      if (!std::isfinite(parents_.total(j))) break;
      const int parent = parents_.node(j);
      if (connect_.TryConnect(tree_.node(parent), target, &edge_) != ConnectOutcome::kConnected) {
        continue;
      }
      const int x_new = tree_.AddChild(system_, parent, std::move(edge_));
      edge_ = Edge();
      goal_edge_failed_.push_back(0);
      index_.Insert(x_new, tree_.node(x_new).position);
      if (index_.size() >= regrid_at_) {
        index_.Regrid(radius_.Radius(index_.size()));
        regrid_at_ *= 2;
      }
      return x_new;
    }
    return -1;
  }

  // q within r of x_new becomes x_new's child when cost(x_new) +
  // SegCostFull(x_new, q) and then the exact edge's cost beat cost(q).
  void Rewire(int x_new, double r) {
    index_.Radius(tree_.node(x_new).position, r, &near_);
    for (int q : near_) {
      if (q == 0 || q == x_new || q == tree_.node(x_new).parent) continue;
      const double sc = connect_.SegCostFull(tree_.node(x_new).state, tree_.node(q).state);
      const double bound = tree_.node(q).cost - kImprovement;
      if (!(tree_.node(x_new).cost + sc < bound)) continue;
      if (connect_.TryConnect(tree_.node(x_new), ConnectTarget::Full(tree_.node(q).state),
                              &edge_, bound) != ConnectOutcome::kConnected) {
        continue;
      }
      tree_.Reparent(system_, q, x_new, std::move(edge_));
      edge_ = Edge();
      ++result_->stats.rewires;
    }
  }

  // Offers the nodes near the goal as its parent (see the header); a node
  // whose goal edge failed is not offered again.
  void ImproveGoal(double r) {
    index_.Radius(goal_target_, r, &near_);
    near_.erase(std::remove_if(near_.begin(), near_.end(),
                               [&](int i) { return goal_edge_failed_[i] || i == goal_; }),
                near_.end());
    if (near_.empty()) return;
    const ConnectTarget target = problem_.goal_state
                                     ? ConnectTarget::Full(*problem_.goal_state, /*goal=*/true)
                                     : ConnectTarget::Partial(goal_target_, /*goal=*/true);
    parents_.Rank(tree_, near_, target, &connect_);
    const double bound = (goal_ >= 0 ? tree_.node(goal_).cost
                                     : std::numeric_limits<double>::infinity()) -
                         kImprovement;
    for (int j : parents_.Sorted()) {
      if (!(parents_.total(j) < bound)) return;  // sorted: nothing better follows
      const int x = parents_.node(j);
      if (goal_ >= 0 && tree_.node(goal_).parent == x) continue;  // its cost already counts
      const ConnectOutcome outcome = connect_.TryConnect(tree_.node(x), target, &edge_, bound);
      if (outcome == ConnectOutcome::kNotCheaper) continue;
      if (outcome != ConnectOutcome::kConnected) {
        goal_edge_failed_[x] = 1;
        continue;
      }
      ++result_->stats.goal_connections;
      if (goal_ < 0) {
        goal_ = tree_.AddChild(system_, x, std::move(edge_));
        goal_edge_failed_.push_back(1);  // the goal is never a parent
      } else {
        tree_.MoveLeaf(system_, goal_, x, std::move(edge_));
      }
      edge_ = Edge();
      return;
    }
  }

  void Finish(int64_t it, bool timed_out) {
    if (goal_ >= 0) {
      result_->status = PlannerStatus::kSolved;
      result_->goal_node = goal_;
      result_->message = absl::StrFormat(
          "solved: cost %.6g after %d iterations (%d improvements), %d nodes, %d rewires",
          tree_.node(goal_).cost, it, result_->anytime.size(), tree_.size(),
          result_->stats.rewires);
    } else if (timed_out) {
      result_->status = PlannerStatus::kTimedOut;
      result_->message =
          absl::StrFormat("time limit %.3g s reached after %d iterations, goal not reached",
                          deadline_.limit_s(), it);
    } else {
      result_->status = PlannerStatus::kNoSolution;
      result_->message = absl::StrFormat("%d iterations (%d nodes) did not reach the goal", it,
                                         tree_.size());
    }
  }

  const KinoRrtStarOptions& options_;
  const PlanningProblem& problem_;
  const System& system_;
  const Eigen::Vector2d goal_target_;
  const Deadline& deadline_;
  PlannerResult* result_;
  Tree& tree_;
  const ConnectionRadiusRule radius_;
  // Cells of about the radius for the nodes it holds, re-bucketed at every
  // doubling (the rule's radius shrinks with n; the answers do not depend
  // on the cells, only the query cost: cells sized for max_iterations made
  // the early queries of a run with a large cap scan a huge, nearly empty
  // grid).
  CountedNeighborIndex index_;
  int regrid_at_ = 2;
  Connector connect_;
  ParentRanking parents_;
  PositionSampler sampler_;
  Rng rng_;
  int goal_ = -1;                         // tree node of the goal leaf
  std::vector<char> goal_edge_failed_ = std::vector<char>(1, 0);  // per node
  std::vector<int> near_;
  Edge edge_;
  double last_logged_ = std::numeric_limits<double>::infinity();
};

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

void KinoRrtStar::DoSolve(const PlanningProblem& problem, const Termination& /*termination*/,
                          const internal::Deadline& deadline, PlannerResult* result) {
  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }
  RrtSearch(options_, problem, *goal_target, deadline, result).Run();
}

}  // namespace kinoplan
