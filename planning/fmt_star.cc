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
#include "planning/connect.h"
#include "planning/connection_radius.h"
#include "planning/fmt_search.h"
#include "planning/goal_region.h"
#include "planning/sample_set.h"
#include "planning/sampler.h"

namespace kinoplan {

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

void FmtStar::DoSolve(const PlanningProblem& problem, const Termination& /*termination*/,
                      const internal::Deadline& deadline, PlannerResult* result) {
  const std::optional<Eigen::Vector2d> goal_target = GoalTarget(problem);
  if (!goal_target) {
    result->status = PlannerStatus::kNoSolution;
    result->message = "no free position within the goal tolerance (goal_region.h)";
    return;
  }
  // V = {start, goal} + n samples.
  const int n = options_.num_samples;
  SampleSet samples(problem, *goal_target);
  Rng rng(options_.seed);
  int drawn = 0;
  switch (DrawSamples(problem, options_.sample_space == FmtStarOptions::SampleSpace::kFull, n,
                      &rng, deadline, &samples, &drawn)) {
    case DrawOutcome::kDone:
      break;
    case DrawOutcome::kTimedOut:
      result->status = PlannerStatus::kTimedOut;
      result->message = absl::StrFormat("time limit %.3g s reached while sampling (%d of %d)",
                                        deadline.limit_s(), drawn, n);
      return;
    case DrawOutcome::kWorkspaceFull:
      result->status = PlannerStatus::kNoSolution;
      result->message = "could not sample a free position: the workspace is (almost) full";
      return;
  }
  result->stats.samples = n;
  result->samples.assign(samples.positions().begin() + 2, samples.positions().end());
  // r_n, then the search.
  result->radius = ConnectionRadiusRule(*problem.collision, options_.radius, options_.radius_eta,
                                        std::min(options_.max_radius, problem.max_radius),
                                        options_.free_area_draws,
                                        problem.FreeArea(options_.free_area_draws))
                       .Radius(n);
  FmtSearch(options_, problem, samples, result->radius, deadline, result).Run();
}

}  // namespace kinoplan
