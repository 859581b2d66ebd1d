#include "planning/solution_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/types/span.h"
#include "dynamics/integrator.h"

namespace kinoplan {
namespace {

absl::Status Fail(const std::string& what) {
  return absl::FailedPreconditionError(absl::StrCat("solution check: ", what));
}

}  // namespace

absl::Status SolutionCheckOptions::Validate() const {
  if (!(resimulation_step_s > 0) || !(state_tolerance > 0) || !(cost_relative_tolerance > 0) ||
      !(max_sample_spacing_s > 0) || !(bounds_tolerance >= 0)) {
    return absl::InvalidArgumentError("solution check options: tolerances must be > 0");
  }
  return absl::OkStatus();
}

absl::Status CheckSolution(const PlanningProblem& problem, const CollisionChecker& checker,
                           const Trajectory& traj, double reported_cost,
                           const SolutionCheckOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  const System& system = *problem.system;
  // 1. The convention.
  if (absl::Status s = ValidateTrajectory(system, traj); !s.ok()) {
    return Fail(std::string(s.message()));
  }
  // 2. Sampling density.
  for (int i = 0; i + 1 < traj.size(); ++i) {
    if (traj.t[i + 1] - traj.t[i] > options.max_sample_spacing_s + 1e-12) {
      return Fail(absl::StrFormat("samples %d and %d are %.6g s apart (> %.3g s)", i, i + 1,
                                  traj.t[i + 1] - traj.t[i], options.max_sample_spacing_s));
    }
  }
  // 3. Start.
  if (problem.start.size() != system.state_dim() ||
      (traj.x[0] - problem.start).cwiseAbs().maxCoeff() > 1e-9) {
    return Fail("x[0] is not the start state");
  }
  // 4 + 5. One re-simulation from the start; positions at every RK4 step.
  std::vector<Eigen::Vector2d> points;
  points.reserve(traj.size() * 6);
  StateVector x = traj.x[0];
  points.push_back(system.Position(x));
  for (int i = 0; i + 1 < traj.size(); ++i) {
    const double h = traj.t[i + 1] - traj.t[i];
    if (h > 0) {
      const int steps =
          std::max(1, static_cast<int>(std::ceil(h / options.resimulation_step_s - 1e-9)));
      const double dt = h / steps;
      for (int k = 0; k < steps; ++k) {
        const double s0 = static_cast<double>(k) / steps;
        const double s1 = static_cast<double>(k + 1) / steps;
        const ControlVector u0 = traj.u[i] + s0 * (traj.u[i + 1] - traj.u[i]);
        const ControlVector u1 = traj.u[i] + s1 * (traj.u[i + 1] - traj.u[i]);
        x = Rk4Step(system, x, u0, u1, dt);
        const Eigen::Vector2d p = system.Position(x);
        if (!checker.PointFree(p)) {
          return Fail(absl::StrFormat("re-simulated position (%.9g, %.9g) at t = %.6g s collides",
                                      p.x(), p.y(), traj.t[i] + (k + 1) * dt));
        }
        points.push_back(p);
      }
    }
    const double gap = (x - traj.x[i + 1]).cwiseAbs().maxCoeff();
    if (!(gap <= options.state_tolerance)) {
      return Fail(absl::StrFormat(
          "re-simulated state at sample %d (t = %.6g s) is %.3g from the trajectory's (> %.3g)",
          i + 1, traj.t[i + 1], gap, options.state_tolerance));
    }
  }
  if (!checker.PathFree(absl::MakeConstSpan(points))) {
    // Locate the first colliding segment for the message.
    for (size_t k = 0; k + 1 < points.size(); ++k) {
      if (!checker.SegmentFree(points[k], points[k + 1])) {
        return Fail(absl::StrFormat(
            "re-simulated path collides between (%.9g, %.9g) and (%.9g, %.9g)", points[k].x(),
            points[k].y(), points[k + 1].x(), points[k + 1].y()));
      }
    }
    return Fail("re-simulated path collides");
  }
  // 6. Goal.
  const Eigen::Vector2d end = system.Position(traj.x.back());
  const double miss = (end - problem.goal_position).norm();
  if (!(miss <= problem.goal_tolerance)) {
    return Fail(absl::StrFormat("ends %.6g from the goal position (tolerance %.6g)", miss,
                                problem.goal_tolerance));
  }
  if (problem.goal_state.has_value()) {
    const double d = (traj.x.back() - *problem.goal_state).cwiseAbs().maxCoeff();
    if (!(d <= options.state_tolerance)) {
      return Fail(absl::StrFormat("ends %.3g from the full goal state (> %.3g)", d,
                                  options.state_tolerance));
    }
  }
  // 7. Cost.
  const double integral = TrajectoryCost(problem.cost, traj);
  if (!(std::abs(integral - reported_cost) <=
        options.cost_relative_tolerance * std::max(1.0, std::abs(integral)))) {
    return Fail(absl::StrFormat("reported cost %.12g differs from the integral %.12g",
                                reported_cost, integral));
  }
  // 8. Bounds.
  for (int i = 0; i < traj.size(); ++i) {
    if (!system.StateWithinBounds(traj.x[i], options.bounds_tolerance)) {
      return Fail(absl::StrFormat("state at sample %d is outside the system's bounds", i));
    }
    if (!system.ControlWithinBounds(traj.u[i], options.bounds_tolerance)) {
      return Fail(absl::StrFormat("control at sample %d is outside the system's bounds", i));
    }
  }
  return absl::OkStatus();
}

}  // namespace kinoplan
