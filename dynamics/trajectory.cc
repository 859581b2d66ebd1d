#include "dynamics/trajectory.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "dynamics/integrator.h"

namespace kinoplan {

void Trajectory::Concatenate(const Trajectory& next, double continuity_tolerance) {
  if (next.empty()) return;
  if (empty()) {
    *this = next;
    return;
  }
  KINOPLAN_CHECK((next.x.front() - x.back()).cwiseAbs().maxCoeff() <= continuity_tolerance)
      << "discontinuous concatenation: " << (next.x.front() - x.back()).transpose();
  const double offset = t.back() - next.t.front();
  const bool control_continuous = (next.u.front() - u.back()).cwiseAbs().maxCoeff() == 0.0;
  for (int i = control_continuous ? 1 : 0; i < next.size(); ++i) {
    // The boundary sample of `next` keeps this trajectory's state exactly.
    Append(next.t[i] + offset, i == 0 ? x.back() : next.x[i], next.u[i]);
  }
}

absl::Status ValidateTrajectory(const System& system, const Trajectory& traj) {
  if (traj.x.size() != traj.t.size() || traj.u.size() != traj.t.size()) {
    return absl::InvalidArgumentError(absl::StrCat("trajectory: t, x, u have sizes ",
                                                   traj.t.size(), ", ", traj.x.size(), ", ",
                                                   traj.u.size()));
  }
  if (traj.empty()) return absl::InvalidArgumentError("trajectory: empty");
  for (int i = 0; i < traj.size(); ++i) {
    if (traj.x[i].size() != system.state_dim() || traj.u[i].size() != system.control_dim()) {
      return absl::InvalidArgumentError(
          absl::StrCat("trajectory: sample ", i, " has the wrong dimension"));
    }
    if (!std::isfinite(traj.t[i]) || !traj.x[i].allFinite() || !traj.u[i].allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat("trajectory: sample ", i, " is not finite"));
    }
    if (i > 0) {
      if (traj.t[i] < traj.t[i - 1]) {
        return absl::InvalidArgumentError(
            absl::StrCat("trajectory: t decreases at sample ", i));
      }
      if (traj.t[i] == traj.t[i - 1]) {
        if (traj.x[i] != traj.x[i - 1]) {
          return absl::InvalidArgumentError(absl::StrCat(
              "trajectory: samples ", i - 1, " and ", i, " share t but not x"));
        }
        if (i > 1 && traj.t[i - 2] == traj.t[i]) {
          return absl::InvalidArgumentError(
              absl::StrCat("trajectory: t repeats three times at sample ", i));
        }
      }
    }
  }
  return absl::OkStatus();
}

double TrajectoryCost(const RunningCost& cost, const Trajectory& traj) {
  double total = 0.0;
  for (int i = 0; i + 1 < traj.size(); ++i) {
    const double h = traj.t[i + 1] - traj.t[i];
    if (h > 0) total += cost.IntegralLinear(traj.u[i], traj.u[i + 1], h);
  }
  return total;
}

std::vector<StateVector> Resimulate(const System& system, const Trajectory& traj,
                                    double max_step) {
  KINOPLAN_CHECK(max_step > 0);
  std::vector<StateVector> out;
  if (traj.empty()) return out;
  out.reserve(traj.size());
  StateVector x = traj.x.front();
  out.push_back(x);
  for (int i = 0; i + 1 < traj.size(); ++i) {
    const double h = traj.t[i + 1] - traj.t[i];
    if (h > 0) {
      const int steps = std::max(1, static_cast<int>(std::ceil(h / max_step - 1e-9)));
      x = Rk4Integrate(system, x, traj.u[i], traj.u[i + 1], h, steps);
    }
    out.push_back(x);
  }
  return out;
}

ControlVector ControlAt(const Trajectory& traj, double time) {
  KINOPLAN_CHECK(!traj.empty());
  if (time <= traj.t.front()) return traj.u.front();
  if (time >= traj.t.back()) return traj.u.back();
  // First sample with t > time; the interval is [i-1, i].
  const int i = static_cast<int>(
      std::upper_bound(traj.t.begin(), traj.t.end(), time) - traj.t.begin());
  const double h = traj.t[i] - traj.t[i - 1];
  const double s = h > 0 ? (time - traj.t[i - 1]) / h : 1.0;
  return traj.u[i - 1] + s * (traj.u[i] - traj.u[i - 1]);
}

}  // namespace kinoplan
