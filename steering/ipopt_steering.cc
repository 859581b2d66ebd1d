#include "steering/ipopt_steering.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace kinoplan {

IpoptCollocationOptions IpoptSteering::DefaultOptions() {
  IpoptCollocationOptions o;
  o.max_sample_spacing = kMaxSampleSpacing;
  o.bound_tolerance = kBoundTolerance;
  return o;
}

IpoptSteering::IpoptSteering(std::unique_ptr<IpoptCollocation> solver)
    : solver_(std::move(solver)) {
  solver_->set_stop_request([this] { return ShouldStop(); });
}

absl::StatusOr<std::unique_ptr<IpoptSteering>> IpoptSteering::Create(
    const System& system, RunningCost cost, IpoptCollocationOptions options) {
  if (!(options.max_sample_spacing <= kMaxSampleSpacing)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "IpoptSteering: options.max_sample_spacing = ", options.max_sample_spacing,
        " must be <= ", kMaxSampleSpacing, " s (the planners' edge sampling)"));
  }
  if (!(options.bound_tolerance <= kBoundTolerance)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "IpoptSteering: options.bound_tolerance = ", options.bound_tolerance, " must be <= ",
        kBoundTolerance, " (the edge checker's)"));
  }
  absl::StatusOr<std::unique_ptr<IpoptCollocation>> solver =
      IpoptCollocation::Create(system, std::move(cost), options);
  if (!solver.ok()) return solver.status();
  return std::unique_ptr<IpoptSteering>(new IpoptSteering(*std::move(solver)));
}

const CollocationResult* IpoptSteering::SolveCached(const StateVector& from,
                                                    const Eigen::Vector2d& to) {
  if (!(last_cached_ && last_from_ == from && last_to_ == to)) {
    last_.reset();
    last_cached_ = false;
    absl::StatusOr<CollocationResult> r =
        solver_->Solve(CollocationProblem::Partial(system(), from, to));
    // Invalid input (e.g. a start outside the bounds) is "not steerable".
    if (!r.ok()) return nullptr;
    last_ = *std::move(r);
    last_from_ = from;
    last_to_ = to;
    // A stopped solve says nothing about the pair: solve it again next time.
    last_cached_ = last_->status != CollocationStatus::kStopped;
  }
  return last_->ok() ? &*last_ : nullptr;
}

double IpoptSteering::DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                                       double* duration) {
  const CollocationResult* r = SolveCached(from, to);
  if (r == nullptr) return kInfeasible;
  if (duration != nullptr) *duration = r->tf;
  return r->cost;
}

bool IpoptSteering::DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to,
                                   Edge* edge) {
  const CollocationResult* r = SolveCached(from, to);
  if (r == nullptr) return false;
  edge->trajectory = r->trajectory;
  edge->end_state = r->trajectory.x.back();
  edge->cost = r->cost;
  edge->duration = r->tf;
  edge->end_error = (system().Position(edge->end_state) - to).norm();
  return true;
}

}  // namespace kinoplan
