#include "planning/refine.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace kinoplan {

absl::Status RefineOptions::Validate() const {
  if (absl::Status s = refiner.Validate(); !s.ok()) return s;
  if (absl::Status s = check.Validate(); !s.ok()) return s;
  if (!std::isfinite(safety_margin) || safety_margin < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("RefineOptions: safety_margin = ", safety_margin, " must be finite, >= 0"));
  }
  if (retries < 0) return absl::InvalidArgumentError("RefineOptions: retries must be >= 0");
  if (!(time_limit_s > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("RefineOptions: time_limit_s = ", time_limit_s, " must be > 0"));
  }
  return absl::OkStatus();
}

absl::StatusOr<RefinedPlan> RefinePlan(const PlanningProblem& problem,
                                       const CollisionChecker& exact, const Trajectory& plan,
                                       int edges, const RefineOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (problem.system == nullptr) {
    return absl::InvalidArgumentError("RefinePlan: problem.system is not set");
  }
  const System& system = *problem.system;
  if (absl::Status s = ValidateTrajectory(system, plan); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("RefinePlan: plan: ", s.message()));
  }
  if (plan.size() < 2 || problem.start.size() != system.state_dim() ||
      !((plan.x[0] - problem.start).cwiseAbs().maxCoeff() <= 1e-9)) {
    return absl::InvalidArgumentError(
        "RefinePlan: plan: x[0] is not problem.start (or fewer than 2 samples)");
  }
  RefinedPlan out;
  out.cost_before = TrajectoryCost(problem.cost, plan);
  if (absl::Status s = CheckSolution(problem, exact, plan, out.cost_before, options.check);
      !s.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("RefinePlan: plan does not pass the solution check: ", s.message()));
  }
  const auto elapsed_s = [started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  const auto finish = [&](RefinedPlan r) {
    r.time_s = elapsed_s();
    return r;
  };
  const auto out_of_time = [&] { return elapsed_s() > options.time_limit_s; };
  const std::string out_of_time_status =
      absl::StrFormat("not refined: the time limit of %g s passed", options.time_limit_s);
  out.trajectory = plan;
  out.cost_after = out.cost_before;
  absl::StatusOr<std::unique_ptr<TrajectoryRefiner>> refiner =
      TrajectoryRefiner::Create(system, problem.cost, options.refiner);
  if (!refiner.ok()) {
    out.status = absl::StrCat("not refined: ", refiner.status().message());
    return finish(std::move(out));
  }
  RefinementProblem rp;
  rp.start = problem.start;
  rp.obstacles = exact.obstacles();
  rp.workspace_min = exact.workspace_min();
  rp.workspace_max = exact.workspace_max();
  rp.goal_position = problem.goal_position;
  rp.goal_tolerance = problem.goal_tolerance;
  rp.goal_state = problem.goal_state;
  rp.edges = edges;
  if (std::isfinite(options.time_limit_s)) (*refiner)->set_stop_request(out_of_time);
  const int n0 = (*refiner)->MeshIntervals(plan.duration(), edges);
  std::string why;
  for (int attempt = 0; attempt <= options.retries; ++attempt) {
    if (out_of_time()) {
      why = out_of_time_status;
      break;
    }
    rp.intervals = std::min(10000, n0 << attempt);
    rp.safety_margin = options.safety_margin * (1 << attempt);
    ++out.attempts;
    absl::StatusOr<RefinementResult> r = (*refiner)->Refine(rp, plan);
    if (!r.ok()) return r.status();  // cannot happen for a validated plan
    out.intervals = r->intervals;
    out.iterations += r->iterations;
    out.rounds += r->rounds;
    if (!r->ok() && out_of_time()) {
      why = out_of_time_status;
      break;
    }
    if (!r->ok() && r->crosses) {  // as a failed check: finer and wider
      why = absl::StrFormat("not refined: attempt %d (N = %d, margin %.3g m): %s", attempt + 1,
                            rp.intervals, rp.safety_margin, r->message);
      continue;
    }
    if (!r->ok()) {
      why = absl::StrCat("not refined: Ipopt: ", r->message);
      break;
    }
    const absl::Status check = CheckSolution(problem, exact, r->trajectory, r->cost, options.check);
    if (!check.ok()) {
      why = absl::StrFormat("not refined: attempt %d (N = %d, margin %.3g m) fails the check: %s",
                            attempt + 1, rp.intervals, rp.safety_margin, check.message());
      continue;
    }
    if (!(r->cost <= out.cost_before)) {
      why = absl::StrFormat("not refined: the local optimum costs more (%.9g > %.9g)", r->cost,
                            out.cost_before);
      break;
    }
    out.applied = true;
    out.status = "refined";
    out.trajectory = std::move(r->trajectory);
    out.cost_after = r->cost;
    return finish(std::move(out));
  }
  out.status = why;
  return finish(std::move(out));
}

}  // namespace kinoplan
