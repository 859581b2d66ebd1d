#include "collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "base/check.h"
#include "collision/geometry.h"

namespace kinoplan {

CollisionChecker::CollisionChecker(const Scenario& scenario, double margin)
    : workspace_min_(scenario.workspace_min),
      workspace_max_(scenario.workspace_max),
      inflation_(scenario.robot_radius + margin) {
  KINOPLAN_CHECK(std::isfinite(margin) && margin >= 0) << "margin = " << margin;
  KINOPLAN_CHECK(std::isfinite(scenario.robot_radius) && scenario.robot_radius >= 0)
      << "robot_radius = " << scenario.robot_radius;
  KINOPLAN_CHECK((workspace_min_.array() < workspace_max_.array()).all())
      << "empty workspace";
  for (const Obstacle& o : scenario.obstacles) {
    if (const Circle* c = std::get_if<Circle>(&o.shape)) {
      KINOPLAN_CHECK(c->radius >= 0) << "circle radius " << c->radius;
      const double r = c->radius + inflation_;
      discs_.push_back(Disc{c->center, r, r * r});
      obstacles_.push_back(InflatedObstacle::Disc(c->center, r));
      disc_aabbs_.push_back(
          Aabb{c->center.x() - r, c->center.y() - r, c->center.x() + r, c->center.y() + r});
    } else {
      const Box& b = std::get<Box>(o.shape);
      KINOPLAN_CHECK((b.min.array() <= b.max.array()).all()) << "box with min > max";
      boxes_.push_back(RoundedBox{b.min, b.max});
      obstacles_.push_back(InflatedObstacle::RoundedBox(b.min, b.max, inflation_));
      box_aabbs_.push_back(Aabb{b.min.x() - inflation_, b.min.y() - inflation_,
                                b.max.x() + inflation_, b.max.y() + inflation_});
    }
  }
}

bool CollisionChecker::PointFree(const Eigen::Vector2d& p) const {
  // Written so that NaN compares as not free.
  if (!(p.x() > workspace_min_.x() && p.x() < workspace_max_.x() && p.y() > workspace_min_.y() &&
        p.y() < workspace_max_.y())) {
    return false;
  }
  for (const Disc& d : discs_) {
    if ((p - d.center).squaredNorm() <= d.radius_squared) return false;
  }
  for (const RoundedBox& b : boxes_) {
    if (geometry::PointInRoundedBox(p, b.lo, b.hi, inflation_)) return false;
  }
  return true;
}

bool CollisionChecker::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  // The open workspace is convex: the segment stays inside iff both ends do.
  if (!(a.x() > workspace_min_.x() && a.x() < workspace_max_.x() &&
        a.y() > workspace_min_.y() && a.y() < workspace_max_.y() &&
        b.x() > workspace_min_.x() && b.x() < workspace_max_.x() &&
        b.y() > workspace_min_.y() && b.y() < workspace_max_.y())) {
    return false;
  }
  const double min_x = std::min(a.x(), b.x()), max_x = std::max(a.x(), b.x());
  const double min_y = std::min(a.y(), b.y()), max_y = std::max(a.y(), b.y());
  // Closed boxes: an obstacle box that only touches the segment's box is
  // tested exactly.
  auto overlaps = [&](const Aabb& box) {
    return box.min_x <= max_x && box.max_x >= min_x && box.min_y <= max_y && box.max_y >= min_y;
  };
  const std::size_t nd = discs_.size();
  for (std::size_t i = 0; i < nd; ++i) {
    if (!overlaps(disc_aabbs_[i])) continue;
    if (geometry::PointSegmentDistanceSquared(discs_[i].center, a, b) <=
        discs_[i].radius_squared) {
      return false;
    }
  }
  const std::size_t nb = boxes_.size();
  for (std::size_t i = 0; i < nb; ++i) {
    if (!overlaps(box_aabbs_[i])) continue;
    if (geometry::SegmentTouchesRoundedBox(a, b, boxes_[i].lo, boxes_[i].hi, inflation_)) {
      return false;
    }
  }
  return true;
}

bool CollisionChecker::PathFree(absl::Span<const Eigen::Vector2d> points) const {
  if (points.empty()) return true;
  if (points.size() == 1) return PointFree(points[0]);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (!SegmentFree(points[i], points[i + 1])) return false;
  }
  return true;
}

double CollisionChecker::Clearance(const Eigen::Vector2d& p) const {
  if (std::isnan(p.x()) || std::isnan(p.y())) return -std::numeric_limits<double>::infinity();
  double d = std::min(std::min(p.x() - workspace_min_.x(), workspace_max_.x() - p.x()),
                      std::min(p.y() - workspace_min_.y(), workspace_max_.y() - p.y()));
  for (const Disc& disc : discs_) d = std::min(d, (p - disc.center).norm() - disc.radius);
  for (const RoundedBox& b : boxes_) {
    d = std::min(d, geometry::SignedDistanceToBox(p, b.lo, b.hi) - inflation_);
  }
  return d;
}

}  // namespace kinoplan
