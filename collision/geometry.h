// Exact 2-D primitives behind the scenario checks and the CollisionChecker.
//
//   using namespace kinoplan::geometry;
//   bool hit = SegmentTouchesDisc(a, b, centre, r);        // dist(segment, centre) <= r
//   bool hit2 = SegmentTouchesRoundedBox(a, b, lo, hi, r);  // dist(segment, [lo, hi]) <= r
//   double sd = SignedDistanceToBox(p, lo, hi);             // < 0 inside, 0 on the boundary
//
// Every set here is CLOSED: a segment that only touches a disc or a box
// (distance exactly r) counts as touching. No approximation by sampling: a
// segment {a + t (b - a), t in [0, 1]} is tested as the continuum.
//
// The rounded box of a rectangle R = [lo, hi] and a radius r >= 0 is the
// Minkowski sum R + disc(r) = {p : dist(p, R) <= r}. It is the union of the
// two cross rectangles [lo.x - r, hi.x + r] x [lo.y, hi.y] and
// [lo.x, hi.x] x [lo.y - r, hi.y + r] and the four discs of radius r at the
// corners, which is how SegmentTouchesRoundedBox tests it (slab clipping and
// closest-point distances, no square roots). Degenerate rectangles (lo == hi
// in a coordinate) and zero-length segments are handled.
#ifndef KINOPLAN_COLLISION_GEOMETRY_H_
#define KINOPLAN_COLLISION_GEOMETRY_H_

#include <algorithm>
#include <cmath>

#include "Eigen/Core"

namespace kinoplan::geometry {

// Squared distance from p to the segment [a, b] (a point when a == b).
inline double PointSegmentDistanceSquared(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                          const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d ap = p - a;
  const double dd = d.squaredNorm();
  double t = 0.0;
  if (dd > 0.0) t = std::clamp(ap.dot(d) / dd, 0.0, 1.0);
  return (ap - t * d).squaredNorm();
}

// True when the closed disc (centre, r) and the segment [a, b] share a point.
inline bool SegmentTouchesDisc(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& centre, double r) {
  return PointSegmentDistanceSquared(centre, a, b) <= r * r;
}

// True when the segment [a, b] meets the closed axis-aligned rectangle
// [lo, hi] (Liang-Barsky slab clipping of t in [0, 1]).
inline bool SegmentTouchesBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    // Divisions, not a reciprocal: 1 / d overflows for subnormal d and
    // 0 * inf would be NaN.
    double ta = (lo[i] - a[i]) / d;
    double tb = (hi[i] - a[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Euclidean distance from p to the closed rectangle [lo, hi] (0 inside).
inline double PointBoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                               const Eigen::Vector2d& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

// Signed distance from p to the rectangle [lo, hi]: the distance to it
// outside, minus the distance to its boundary inside, 0 on the boundary.
inline double SignedDistanceToBox(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                                  const Eigen::Vector2d& hi) {
  const double qx = std::max(lo.x() - p.x(), p.x() - hi.x());  // > 0 outside in x
  const double qy = std::max(lo.y() - p.y(), p.y() - hi.y());
  if (qx <= 0.0 && qy <= 0.0) return std::max(qx, qy);  // inside or on the boundary
  return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
}

// True when p lies in the closed rounded box {q : dist(q, [lo, hi]) <= r}.
inline bool PointInRoundedBox(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                              const Eigen::Vector2d& hi, double r) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return dx * dx + dy * dy <= r * r;
}

// True when the segment [a, b] meets the closed rounded box
// {q : dist(q, [lo, hi]) <= r}, r >= 0 (see the file comment).
inline bool SegmentTouchesRoundedBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                     double r) {
  if (r == 0.0) return SegmentTouchesBox(a, b, lo, hi);
  const Eigen::Vector2d rx(r, 0.0), ry(0.0, r);
  if (SegmentTouchesBox(a, b, lo - rx, hi + rx)) return true;
  if (SegmentTouchesBox(a, b, lo - ry, hi + ry)) return true;
  // Only the corner discs are left; a segment that misses both cross
  // rectangles can touch the rounded box only there.
  const double r2 = r * r;
  return PointSegmentDistanceSquared(lo, a, b) <= r2 ||
         PointSegmentDistanceSquared(hi, a, b) <= r2 ||
         PointSegmentDistanceSquared(Eigen::Vector2d(lo.x(), hi.y()), a, b) <= r2 ||
         PointSegmentDistanceSquared(Eigen::Vector2d(hi.x(), lo.y()), a, b) <= r2;
}

}  // namespace kinoplan::geometry

#endif  // KINOPLAN_COLLISION_GEOMETRY_H_
