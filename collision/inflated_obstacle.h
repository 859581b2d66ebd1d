// One inflated obstacle as an optimiser sees it: its signed distance with
// gradient and (where it exists) Hessian.
//
//   CollisionChecker checker(scenario);
//   for (const InflatedObstacle& o : checker.obstacles()) {       // file order
//     DistanceDerivatives d = o.SignedDistance(p);
//     // d.value > 0: free of this obstacle, by exactly d.value metres;
//     // d.gradient, d.hessian: derivatives of d.value at p (see below).
//   }
//
// The obstacles are the checker's inflated ones (inflation = robot_radius +
// margin, collision_checker.h): a disc (centre, radius + inflation) or the
// rounded box {q : dist(q, [lo, hi]) <= inflation}. SignedDistance(p).value
// is, for each, exactly the term Clearance() takes the minimum of.
//
// Derivatives (n = d.gradient, a unit vector):
//  - disc: value = |p - c| - R, n = (p - c) / |p - c|, H = (I - n n') / |p - c|.
//    Smooth except at p = c (there n = (1, 0), H = 0 are returned).
//  - rounded box, p outside the box: value = dist(p, box) - r. In a face
//    region (p beside a side) n is the side's outward normal and H = 0; in a
//    corner region n = (p - corner) / |p - corner| and H as for a disc at the
//    corner. C^1 outside the box (the distance to a convex set is), the
//    Hessian is piecewise (it jumps across the face / corner borders).
//  - rounded box, p inside the box: value = -(distance to the nearest side)
//    - r, n = that side's outward normal, H = 0: only continuous (the nearest
//    side switches on the box's medial axis).
// Convexity makes linearisations conservative: for every q,
//   value(q) >= value(p) + n . (q - p)
// (the distance to a convex set is convex outside it), so a point q with
// value(p) + n . (q - p) > 0 is outside the inflated obstacle: a separating
// half-plane (the refinement uses this for boxes).
#ifndef KINOPLAN_COLLISION_INFLATED_OBSTACLE_H_
#define KINOPLAN_COLLISION_INFLATED_OBSTACLE_H_

#include <cmath>

#include "Eigen/Core"

namespace kinoplan {

struct DistanceDerivatives {
  double value = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
};

struct InflatedObstacle {
  enum class Kind { kDisc, kRoundedBox };
  Kind kind = Kind::kDisc;
  // Disc: centre and inflated radius. Rounded box: the box as written and
  // the rounding radius (the inflation).
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  double radius = 0.0;

  static InflatedObstacle Disc(const Eigen::Vector2d& center, double radius) {
    InflatedObstacle o;
    o.kind = Kind::kDisc;
    o.center = center;
    o.radius = radius;
    return o;
  }
  static InflatedObstacle RoundedBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                     double radius) {
    InflatedObstacle o;
    o.kind = Kind::kRoundedBox;
    o.lo = lo;
    o.hi = hi;
    o.radius = radius;
    return o;
  }

  DistanceDerivatives SignedDistance(const Eigen::Vector2d& p) const;
  // Whether the segment [a, b] passes through the obstacle from one side
  // to the other (tunnels), as opposed to clipping its boundary (a chord
  // across a corner or a cap): for a box, the segment meets the box [lo,
  // hi] itself and its ends lie beyond opposite faces on some axis (a < lo
  // and b > hi, or the reverse); for a disc, it passes within half the
  // radius of the centre.
  bool Tunnels(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
};

// The derivatives of |p - c| - r (the disc case above).
DistanceDerivatives PointDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double r);

}  // namespace kinoplan

#endif  // KINOPLAN_COLLISION_INFLATED_OBSTACLE_H_
