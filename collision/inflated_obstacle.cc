#include "collision/inflated_obstacle.h"

#include <algorithm>

#include "collision/geometry.h"

namespace kinoplan {

DistanceDerivatives PointDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r) {
  DistanceDerivatives d;
  const Eigen::Vector2d e = p - c;
  const double len = e.norm();
  d.value = len - r;
  if (len > 0.0) {
    d.gradient = e / len;
    d.hessian = (Eigen::Matrix2d::Identity() - d.gradient * d.gradient.transpose()) / len;
  } else {
    d.gradient = Eigen::Vector2d(1.0, 0.0);
  }
  return d;
}

DistanceDerivatives InflatedObstacle::SignedDistance(const Eigen::Vector2d& p) const {
  if (kind == Kind::kDisc) return PointDistance(p, center, radius);
  // Per-axis excess beyond the box (> 0 outside on that axis), and the side.
  double q[2], side[2];
  for (int i = 0; i < 2; ++i) {
    const double below = lo[i] - p[i], above = p[i] - hi[i];
    q[i] = std::max(below, above);
    side[i] = above >= below ? 1.0 : -1.0;
  }
  DistanceDerivatives d;
  if (q[0] > 0.0 && q[1] > 0.0) {  // corner region
    const Eigen::Vector2d corner(side[0] > 0 ? hi[0] : lo[0], side[1] > 0 ? hi[1] : lo[1]);
    return PointDistance(p, corner, radius);
  }
  // Face region (outside on at most one axis) or inside: the axis of the
  // larger excess; H = 0.
  const int axis = q[0] >= q[1] ? 0 : 1;
  d.value = q[axis] - radius;
  d.gradient[axis] = side[axis];
  return d;
}

bool InflatedObstacle::Tunnels(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (kind == Kind::kDisc) {
    return geometry::PointSegmentDistanceSquared(center, a, b) < 0.25 * radius * radius;
  }
  if (!geometry::SegmentTouchesBox(a, b, lo, hi)) return false;
  for (int i = 0; i < 2; ++i) {
    if ((a[i] < lo[i] && b[i] > hi[i]) || (b[i] < lo[i] && a[i] > hi[i])) return true;
  }
  return false;
}

}  // namespace kinoplan
