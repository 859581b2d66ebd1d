#include "planning/fmt_pff.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "planning/connect.h"
#include "planning/connection_radius.h"
#include "planning/exact_rewire.h"
#include "planning/fmt_search.h"
#include "base/check.h"
#include "planning/goal_region.h"
#include "planning/sample_set.h"
#include "planning/sampler.h"

namespace kinoplan {
namespace {

// Counters and timings of one batch added to the run's.
void AddStats(const PlannerStats& b, PlannerStats* s) {
  s->segcost_evaluations += b.segcost_evaluations;
  s->segcost_batches += b.segcost_batches;
  s->steer_calls += b.steer_calls;
  s->steer_failures += b.steer_failures;
  s->steer_rejected_error += b.steer_rejected_error;
  s->neighbor_queries += b.neighbor_queries;
  s->edge_checks += b.edge_checks;
  s->edges_in_collision += b.edges_in_collision;
  s->edges_out_of_bounds += b.edges_out_of_bounds;
  s->rewires += b.rewires;
  s->goal_connections += b.goal_connections;
  s->segcost_s += b.segcost_s;
  s->steer_s += b.steer_s;
  s->neighbor_s += b.neighbor_s;
  s->collision_s += b.collision_s;
}

}  // namespace

absl::Status FmtPffOptions::Validate() const {
  if (absl::Status s = fmt.Validate(); !s.ok()) return s;
  if (fmt.sample_space != FmtStarOptions::SampleSpace::kPartial) {
    return absl::InvalidArgumentError(
        "fmt_pff.fmt.sample_space: must be kPartial (FMT*PFF samples positions)");
  }
  if (!(radius_floor >= 0) || !std::isfinite(radius_floor)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_pff.radius_floor: must be finite and >= 0, got ", radius_floor));
  }
  if (!(rewire_radius > 0) || !std::isfinite(rewire_radius)) {
    return absl::InvalidArgumentError(
        absl::StrCat("fmt_pff.rewire_radius: must be finite and > 0, got ", rewire_radius));
  }
  if (max_samples < fmt.num_samples) {
    return absl::InvalidArgumentError(absl::StrCat("fmt_pff.max_samples: must be >= ",
                                                   "fmt.num_samples (", fmt.num_samples,
                                                   "), got ", max_samples));
  }
  if (refine) {
    if (absl::Status s = refine_options.Validate(); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("fmt_pff.refine_options: ", s.message()));
    }
  }
  return absl::OkStatus();
}

absl::Status FmtPff::ValidateFor(const PlanningProblem& problem) const {
  if (absl::Status s = options_.Validate(); !s.ok()) return s;
  // Algorithm 1's needs (a full goal state needs SteerFull).
  return FmtStar(options_.fmt).CheckApplicable(problem);
}

void FmtPff::DoSolve(const PlanningProblem& problem, const Termination& termination,
                     const internal::Deadline& deadline, PlannerResult* result) {
  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }
  const FmtStarOptions& fmt = options_.fmt;
  const double cap = std::min(fmt.max_radius, problem.max_radius);
  const ConnectionRadiusRule rule(*problem.collision, fmt.radius, fmt.radius_eta, cap,
                                  fmt.free_area_draws);
  const double cap_and_diagonal =
      std::min(cap, (problem.collision->workspace_max() - problem.collision->workspace_min()).norm());
  const bool batches = std::isfinite(termination.time_limit_s);
  const bool rewire = options_.exact_rewire && problem.steering->supports_full();
  SampleSet samples(problem, *goal_target);
  Rng rng(fmt.seed);
  double best = std::numeric_limits<double>::infinity();
  // The lowest cost logged so far (tree or refined): the log stays strictly decreasing.
  double logged = std::numeric_limits<double>::infinity();
  const auto log = [&](double time_s, int64_t iteration, double cost) {
    if (cost < logged) {
      result->anytime.push_back({time_s, iteration, cost});
      logged = cost;
    }
  };
  const CollisionChecker& refine_checker =
      options_.refine_checker != nullptr ? *options_.refine_checker : *problem.collision;
  double refine_s = 0.0;  // all the refinements' wall time
  int64_t expansions = 0;
  int best_batch = -1, best_n = 0, batch = 0;
  PlannerResult last;  // the last batch's search (status and message when nothing solved)
  for (int n = fmt.num_samples;; ++batch) {
    // The first n draws of the stream: add the ones this batch is missing.
    int drawn = 0;
    const int missing = n - (samples.size() - 2);
    const DrawOutcome drew = DrawSamples(problem, /*full_states=*/false, missing, &rng, deadline,
                                         &samples, &drawn);
    if (drew != DrawOutcome::kDone) {
      last = PlannerResult();
      last.status = drew == DrawOutcome::kTimedOut ? PlannerStatus::kTimedOut
                                                   : PlannerStatus::kNoSolution;
      last.message = drew == DrawOutcome::kTimedOut
                         ? absl::StrFormat("time limit %.3g s reached while sampling (%d of %d)",
                                           deadline.limit_s(), samples.size() - 2, n)
                         : "could not sample a free position: the workspace is (almost) full";
      break;
    }
    result->stats.samples = n;
    // Deviation 1: the floor under the default rule.
    double r = rule.Radius(n);
    if (fmt.radius == 0.0) r = std::min(std::max(r, options_.radius_floor), cap_and_diagonal);
    // Algorithm 1 to the first goal connection.
    PlannerResult b;
    b.radius = r;
    {
      FmtSearch search(fmt, problem, samples, r, deadline, &b);
      search.Run();
      expansions += search.expansions();
    }
    if (b.solved()) {
      const double fmt_cost = b.tree.node(b.goal_node).cost;
      if (fmt_cost < best) log(b.anytime.front().time_s, expansions, fmt_cost);
      double cost = fmt_cost;
      // Deviation 2: the exact rewire pass, pruned by the best known cost.
      if (rewire) {
        Connector connect(problem, fmt.steer_tolerance, fmt.collision_resolution_s, &b.stats);
        if (batches && batch == 0 && options_.path_rewire_first) {
          const ExactRewireOutcome p =
              ExactRewire(problem, samples.Target(SampleSet::kGoal), options_.rewire_radius,
                          std::min(best, fmt_cost) * (1 + 1e-9), deadline, &connect, &b.stats,
                          &b.tree, b.goal_node, /*path_only=*/true);
          b.stats.rewires += p.reparented;
          if (p.improved && p.cost < std::min(best, fmt_cost)) {
            log(deadline.elapsed_s(), expansions, p.cost);
          }
        }
        const double before_full = b.tree.node(b.goal_node).cost;
        const ExactRewireOutcome o =
            ExactRewire(problem, samples.Target(SampleSet::kGoal), options_.rewire_radius,
                        std::min(best, before_full) * (1 + 1e-9), deadline, &connect, &b.stats,
                        &b.tree, b.goal_node);
        b.stats.rewires += o.reparented;
        cost = b.tree.node(b.goal_node).cost;
        if (o.improved && cost < std::min(best, fmt_cost)) log(deadline.elapsed_s(), expansions, cost);
      }
      AddStats(b.stats, &result->stats);
      if (cost < best) {
        best = cost;
        best_batch = batch;
        best_n = n;
        result->tree = std::move(b.tree);
        result->goal_node = b.goal_node;
        result->radius = r;
        result->samples.assign(samples.positions().begin() + 2, samples.positions().end());
        if (options_.refine) {
          int edges = 0;  // the solution's edges: the goal node's depth
          for (int v = result->goal_node; v > 0; v = result->tree.node(v).parent) ++edges;
          absl::StatusOr<RefinedPlan> refined = RefinePlan(
              problem, refine_checker, result->tree.PathTo(result->goal_node), edges,
              options_.refine_options);
          // The tree's path passes CheckSolution (Solve() extracts the same):
          // a refusal is a broken invariant.
          KINOPLAN_CHECK(refined.ok()) << refined.status().message();
          refine_s += refined->time_s;
          log(deadline.elapsed_s(), expansions, refined->cost_after);
          if (!result->refinement || refined->cost_after < result->refinement->cost_after) {
            result->refinement = *std::move(refined);
          }
          result->refinement->time_s = refine_s;
        }
      }
      last = PlannerResult();
      last.status = PlannerStatus::kSolved;
    } else {
      AddStats(b.stats, &result->stats);
      if (best_batch < 0) {
        result->tree = std::move(b.tree);
        result->radius = r;
        result->samples.assign(samples.positions().begin() + 2, samples.positions().end());
      }
      last.status = b.status;
      last.message = b.message;
    }
    if (!batches || deadline.Expired() || last.status == PlannerStatus::kTimedOut) break;
    if (n > options_.max_samples / 2) break;
    n *= 2;
  }
  if (best_batch >= 0) {
    result->status = PlannerStatus::kSolved;
    result->message = absl::StrFormat(
        "solved: cost %.6g, %d nodes, batch %d of %d (n = %d), %d expansions, r = %.4g", best,
        result->tree.size(), best_batch + 1, batch + 1, best_n, expansions, result->radius);
    return;
  }
  result->status = last.status;
  result->message = last.message;
}

}  // namespace kinoplan
