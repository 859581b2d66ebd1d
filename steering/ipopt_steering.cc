#include "steering/ipopt_steering.h"

#include <utility>

namespace kinoplan {

absl::StatusOr<std::unique_ptr<IpoptSteering>> IpoptSteering::Create(
    const System& system, RunningCost cost, IpoptCollocationOptions options) {
  absl::StatusOr<std::unique_ptr<IpoptCollocation>> solver =
      IpoptCollocation::Create(system, std::move(cost), options);
  if (!solver.ok()) return solver.status();
  return std::unique_ptr<IpoptSteering>(new IpoptSteering(*std::move(solver)));
}

const CollocationResult* IpoptSteering::SolveCached(const StateVector& from,
                                                    const Eigen::Vector2d& to) {
  if (!(last_.has_value() && last_from_ == from && last_to_ == to)) {
    last_.reset();
    absl::StatusOr<CollocationResult> r =
        solver_->Solve(CollocationProblem::Partial(system(), from, to));
    // Invalid input (e.g. a start outside the bounds) is "not steerable".
    if (!r.ok()) return nullptr;
    last_ = *std::move(r);
    last_from_ = from;
    last_to_ = to;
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
