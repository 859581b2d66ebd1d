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
  // The Hermite weights (h00, h10, h01, h11) at s = k / steps, k = 1 ..
  // steps - 1, for the last `steps` seen: the intervals of an edge sampled
  // at equal steps share them (the same expressions, so the same bits).
  constexpr int kCachedSteps = 64;
  double weights[kCachedSteps][4];
  int cached_steps = 0;
  auto hermite = [](int k, int steps, double* h) {
    const double s = static_cast<double>(k) / steps;
    const double s2 = s * s, s3 = s2 * s;
    h[0] = 2 * s3 - 3 * s2 + 1;
    h[1] = s3 - 2 * s2 + s;
    h[2] = -2 * s3 + 3 * s2;
    h[3] = s3 - s2;
  };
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
      const bool cache = steps <= kCachedSteps;
      if (cache && steps != cached_steps) {
        for (int k = 1; k < steps; ++k) hermite(k, steps, weights[k]);
        cached_steps = steps;
      }
      for (int k = 1; k < steps; ++k) {
        double fresh[4];
        const double* h = weights[k];
        if (!cache) {
          hermite(k, steps, fresh);
          h = fresh;
        }
        out->push_back(h[0] * p0 + h[1] * m0 + h[2] * p1 + h[3] * m1);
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
