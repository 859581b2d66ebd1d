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
#include "planning/velocity_descent.h"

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
  if (!(first_report_wait >= 0) || !std::isfinite(first_report_wait)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "fmt_pff.first_report_wait: must be finite and >= 0, got ", first_report_wait));
  }
  if (velocity_descent) {
    if (absl::Status s = descent.Validate(); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("fmt_pff.descent: ", s.message()));
    }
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

namespace {

// One Solve() of fmt_pff: batches of Algorithm 1 (FmtSearch) on the first n
// samples of one stream, each followed by the exact rewire pass, the best
// kept (and refined) across batches. The steps mirror the header's list of
// deviations.
class PffBatches {
 public:
  PffBatches(const FmtPffOptions& options, const PlanningProblem& problem,
             const Termination& termination, const internal::Deadline& deadline,
             const Eigen::Vector2d& goal_target, PlannerResult* result)
      : o_(options),
        fmt_(options.fmt),
        problem_(problem),
        deadline_(deadline),
        result_(result),
        rule_(*problem.collision, fmt_.radius, fmt_.radius_eta,
              std::min(fmt_.max_radius, problem.max_radius), fmt_.free_area_draws,
              problem.FreeArea(fmt_.free_area_draws)),
        cap_and_diagonal_(std::min(std::min(fmt_.max_radius, problem.max_radius),
                                   (problem.collision->workspace_max() -
                                    problem.collision->workspace_min())
                                       .norm())),
        batches_(std::isfinite(termination.time_limit_s)),
        rewire_(options.exact_rewire && problem.steering->supports_full()),
        descend_(options.velocity_descent &&
                 (batches_ || options.descent_without_time_limit)),
        refine_checker_(options.refine_checker != nullptr ? *options.refine_checker
                                                          : *problem.collision),
        samples_(problem, goal_target),
        rng_(fmt_.seed) {}

  void Run() {
    if (batches_ && o_.direct_first) TryDirect();
    for (int n = fmt_.num_samples;; ++batch_) {
      if (!DrawBatch(n)) break;
      result_->stats.samples = n;
      const double r = BatchRadius(n);
      PlannerResult b;  // Algorithm 1 to the first goal connection
      b.radius = r;
      {
        FmtSearch search(fmt_, problem_, samples_, r, deadline_, &b);
        search.Run();
        expansions_ += search.expansions();
      }
      if (b.solved()) {
        const double cost = RewireBatch(&b);
        AddStats(b.stats, &result_->stats);
        if (cost < best_) KeepBest(&b, n, r, cost);
        last_ = PlannerResult();
        last_.status = PlannerStatus::kSolved;
      } else {
        AddStats(b.stats, &result_->stats);
        if (best_batch_ < 0 && !direct_) KeepTree(&b, r);
        last_.status = b.status;
        last_.message = b.message;
      }
      if (!batches_ || deadline_.Expired() || last_.status == PlannerStatus::kTimedOut) break;
      if (n > o_.max_samples / 2) break;
      n *= 2;
    }
    Finish();
  }

 private:
  // The first n draws of the stream: adds the ones this batch is missing.
  // False (and last_ says why) when sampling stopped.
  bool DrawBatch(int n) {
    int drawn = 0;
    const int missing = n - (samples_.size() - 2);
    const DrawOutcome drew = DrawSamples(problem_, /*full_states=*/false, missing, &rng_,
                                         deadline_, &samples_, &drawn);
    if (drew == DrawOutcome::kDone) return true;
    last_ = PlannerResult();
    last_.status =
        drew == DrawOutcome::kTimedOut ? PlannerStatus::kTimedOut : PlannerStatus::kNoSolution;
    last_.message = drew == DrawOutcome::kTimedOut
                        ? absl::StrFormat("time limit %.3g s reached while sampling (%d of %d)",
                                          deadline_.limit_s(), samples_.size() - 2, n)
                        : "could not sample a free position: the workspace is (almost) full";
    return false;
  }

  // Deviation 7: the edge start -> goal (Algorithm 1's connection from the
  // start, without the radius); when it connects, a two-node tree is the
  // first solution (logged, kept and refined like a batch's) and bounds the
  // batches' rewire passes.
  void TryDirect() {
    PlannerResult d;
    Connector connect(problem_, fmt_.steer_tolerance, fmt_.collision_resolution_s, &d.stats);
    d.tree.AddRoot(*problem_.system, problem_.start);
    Edge edge;
    const ConnectOutcome outcome =
        connect.TryConnect(d.tree.node(0), samples_.Target(SampleSet::kGoal), &edge);
    AddStats(d.stats, &result_->stats);
    if (outcome != ConnectOutcome::kConnected) return;
    d.goal_node = d.tree.AddChild(*problem_.system, 0, std::move(edge));
    const double cost = d.tree.node(d.goal_node).cost;
    direct_ = true;
    Log(deadline_.elapsed_s(), cost);
    best_ = cost;
    result_->goal_node = d.goal_node;
    result_->tree = std::move(d.tree);
    result_->radius = 0.0;
    result_->samples.clear();
    if (o_.refine) RefineBest();
  }

  // Deviation 1: the floor under the default rule.
  double BatchRadius(int n) const {
    double r = rule_.Radius(n);
    if (fmt_.radius == 0.0) r = std::min(std::max(r, o_.radius_floor), cap_and_diagonal_);
    return r;
  }

  // Logs Algorithm 1's solution, then deviations 2 and 4: the exact rewire
  // pass (path-only first in batch 0 under a time limit), pruned by the best
  // known cost. Returns the batch's cost.
  double RewireBatch(PlannerResult* b) {
    const double fmt_cost = b->tree.node(b->goal_node).cost;
    // Under a time limit, batch 0 with the path pass: Algorithm 1's solution
    // is reported after that pass, as the better of the two (deviation 6).
    const bool early = batches_ && batch_ == 0 && o_.path_rewire_first && rewire_;
    const bool defer = early && o_.report_after_path_rewire;
    if (fmt_cost < best_ && !defer) Log(b->anytime.front().time_s, fmt_cost);
    if (!rewire_) return fmt_cost;
    Connector connect(problem_, fmt_.steer_tolerance, fmt_.collision_resolution_s, &b->stats);
    // One pass, pruned by the best cost known, then the velocity descent
    // (deviation 8); the solution logged when it improved (and `log`).
    auto pass = [&](bool path_only, bool through_states, bool log,
                    const RewireMilestone* milestone) {
      const double before = b->tree.node(b->goal_node).cost;
      const ExactRewireOutcome o = ExactRewire(
          problem_, samples_.Target(SampleSet::kGoal), o_.rewire_radius,
          std::min(best_, before) * (1 + 1e-9), deadline_, &connect, &b->stats, &b->tree,
          b->goal_node, path_only, through_states, milestone);
      b->stats.rewires += o.reparented;
      bool improved = o.improved;
      if (descend_ && !o.timed_out) {
        improved |= DescendPathVelocities(problem_, samples_.Target(SampleSet::kGoal),
                                          o_.descent, deadline_, &connect, &b->tree,
                                          b->goal_node)
                        .improved;
      }
      if (improved && log) Log(deadline_.elapsed_s(), b->tree.node(b->goal_node).cost);
    };
    auto log_now = [&] { Log(deadline_.elapsed_s(), b->tree.node(b->goal_node).cost); };
    // Under a time limit, batch 0's cheap passes first (deviations 4 and 5);
    // the first report after the path pass (deviation 6), or after the plain
    // full pass when that ends within first_report_wait (deviation 9).
    const bool wait = defer && o_.through_states && o_.first_report_wait > 0;
    if (early) pass(/*path_only=*/true, o_.through_states, /*log=*/!wait, nullptr);
    if (defer && !wait) log_now();
    if (early && o_.through_states) {
      RewireMilestone milestone;
      if (wait) {
        milestone.at_s = deadline_.elapsed_s() * (1 + o_.first_report_wait);
        milestone.fn = log_now;
      }
      pass(/*path_only=*/false, /*through_states=*/false, /*log=*/true,
           wait ? &milestone : nullptr);
      if (wait) log_now();  // no-op when the pass logged lower or the milestone fired
    }
    pass(/*path_only=*/false, o_.through_states, /*log=*/true, nullptr);
    return b->tree.node(b->goal_node).cost;
  }

  // Deviation 3 (anytime): the batch's solution is the best so far.
  void KeepBest(PlannerResult* b, int n, double r, double cost) {
    best_ = cost;
    best_batch_ = batch_;
    best_n_ = n;
    result_->goal_node = b->goal_node;
    KeepTree(b, r);
    if (o_.refine) RefineBest();
  }

  void KeepTree(PlannerResult* b, double r) {
    result_->tree = std::move(b->tree);
    result_->radius = r;
    result_->samples.assign(samples_.positions().begin() + 2, samples_.positions().end());
  }

  // The new best solution refined (planning/refine.h) within what is left
  // of the time limit; the best refinement is kept in result->refinement.
  void RefineBest() {
    RefineOptions options = o_.refine_options;
    if (std::isfinite(deadline_.limit_s())) {
      const double left = deadline_.limit_s() - deadline_.elapsed_s();
      if (!(left > 0)) return;
      options.time_limit_s = std::min(options.time_limit_s, left);
    }
    int edges = 0;  // the solution's edges: the goal node's depth
    for (int v = result_->goal_node; v > 0; v = result_->tree.node(v).parent) ++edges;
    absl::StatusOr<RefinedPlan> refined =
        RefinePlan(problem_, refine_checker_, result_->tree.PathTo(result_->goal_node), edges,
                   options);
    // The tree's path passes CheckSolution (Solve() extracts the same): a
    // refusal is a broken invariant.
    KINOPLAN_CHECK(refined.ok()) << refined.status().message();
    refine_s_ += refined->time_s;
    Log(deadline_.elapsed_s(), refined->cost_after);
    if (!result_->refinement || refined->cost_after < result_->refinement->cost_after) {
      result_->refinement = *std::move(refined);
    }
    result_->refinement->time_s = refine_s_;
  }

  // The log stays strictly decreasing (tree and refined costs alike).
  void Log(double time_s, double cost) {
    if (cost < logged_) {
      result_->anytime.push_back({time_s, expansions_, cost});
      logged_ = cost;
    }
  }

  void Finish() {
    if (best_batch_ < 0 && direct_) {
      result_->status = PlannerStatus::kSolved;
      result_->message = absl::StrFormat(
          "solved: cost %.6g by the direct edge start -> goal (%d batches, none cheaper), %d "
          "expansions",
          best_, batch_ + 1, expansions_);
      return;
    }
    if (best_batch_ >= 0) {
      result_->status = PlannerStatus::kSolved;
      result_->message = absl::StrFormat(
          "solved: cost %.6g, %d nodes, batch %d of %d (n = %d), %d expansions, r = %.4g", best_,
          result_->tree.size(), best_batch_ + 1, batch_ + 1, best_n_, expansions_,
          result_->radius);
      return;
    }
    result_->status = last_.status;
    result_->message = last_.message;
  }

  const FmtPffOptions& o_;
  const FmtStarOptions& fmt_;
  const PlanningProblem& problem_;
  const internal::Deadline& deadline_;
  PlannerResult* result_;
  const ConnectionRadiusRule rule_;
  const double cap_and_diagonal_;
  const bool batches_;
  const bool rewire_;
  const bool descend_;  // deviation 8 in this run
  const CollisionChecker& refine_checker_;
  SampleSet samples_;
  Rng rng_;
  double best_ = std::numeric_limits<double>::infinity();
  double logged_ = std::numeric_limits<double>::infinity();  // lowest cost logged
  double refine_s_ = 0.0;  // all the refinements' wall time
  int64_t expansions_ = 0;
  int best_batch_ = -1, best_n_ = 0, batch_ = 0;
  bool direct_ = false;  // the direct edge (deviation 7) solved
  PlannerResult last_;  // the last batch's search (status and message when nothing solved)
};

}  // namespace

void FmtPff::DoSolve(const PlanningProblem& problem, const Termination& termination,
                     const internal::Deadline& deadline, PlannerResult* result) {
  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }
  PffBatches(options_, problem, termination, deadline, *goal_target, result).Run();
}

}  // namespace kinoplan
