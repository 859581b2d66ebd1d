#include "planning/edge_checker.h"

#include <algorithm>
#include <cmath>

#include "absl/types/span.h"
#include "base/check.h"

namespace kinoplan {

void DensifyPositions(const System& system, const Trajectory& traj, double resolution_s,
                      std::vector<Eigen::Vector2d>* out) {
  KINOPLAN_CHECK(resolution_s >= 0);
  if (traj.empty()) return;
  out->push_back(system.Position(traj.x[0]));
  const auto& idx = system.position_indices();
  // f at sample `f_sample` (reused as the next interval's start).
  StateVector f_start;
  int f_sample = -1;
  for (int i = 0; i + 1 < traj.size(); ++i) {
    const double h = traj.t[i + 1] - traj.t[i];
    if (h <= 0) continue;  // a control jump: same point
    const Eigen::Vector2d p0 = system.Position(traj.x[i]);
    const Eigen::Vector2d p1 = system.Position(traj.x[i + 1]);
    const int steps =
        resolution_s > 0 ? std::max(1, static_cast<int>(std::ceil(h / resolution_s - 1e-9))) : 1;
    if (steps > 1) {
      if (f_sample != i) f_start = system.Derivative(traj.x[i], traj.u[i]);
      const StateVector& f0 = f_start;
      const StateVector f1 = system.Derivative(traj.x[i + 1], traj.u[i + 1]);
      const Eigen::Vector2d m0 = h * Eigen::Vector2d(f0[idx[0]], f0[idx[1]]);
      const Eigen::Vector2d m1 = h * Eigen::Vector2d(f1[idx[0]], f1[idx[1]]);
      for (int k = 1; k < steps; ++k) {
        const double s = static_cast<double>(k) / steps;
        const double s2 = s * s, s3 = s2 * s;
        const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
        const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
        out->push_back(h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1);
      }
      f_start = f1;
      f_sample = i + 1;
    }
    out->push_back(p1);
  }
}

EdgeChecker::EdgeChecker(const System& system, const CollisionChecker& checker,
                         double resolution_s)
    : system_(system), checker_(checker), resolution_s_(resolution_s) {
  KINOPLAN_CHECK(resolution_s >= 0 && std::isfinite(resolution_s));
}

EdgeVerdict EdgeChecker::Check(const Trajectory& edge) {
  for (int i = 0; i < edge.size(); ++i) {
    if (!system_.StateWithinBounds(edge.x[i], 1e-9) ||
        !system_.ControlWithinBounds(edge.u[i], 1e-9)) {
      return EdgeVerdict::kOutOfBounds;
    }
  }
  points_.clear();
  DensifyPositions(system_, edge, resolution_s_, &points_);
  return checker_.PathFree(absl::MakeConstSpan(points_)) ? EdgeVerdict::kValid
                                                          : EdgeVerdict::kCollision;
}

}  // namespace kinoplan
