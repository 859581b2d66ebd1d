#include "collision/collision_checker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <variant>

#include "base/check.h"
#include "collision/geometry.h"

namespace kinoplan {
namespace {

uint64_t Bits(double x) {
  uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// Positions (in `keys`' order) of the first occurrence of each distinct key,
// ascending: O(n log n).
template <std::size_t N>
std::vector<std::size_t> FirstOccurrences(const std::vector<std::array<uint64_t, N>>& keys) {
  std::vector<std::size_t> order(keys.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  std::vector<std::size_t> first;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k == 0 || keys[order[k]] != keys[order[k - 1]]) first.push_back(order[k]);
  }
  std::sort(first.begin(), first.end());
  return first;
}

}  // namespace

CollisionChecker::CollisionChecker(const Scenario& scenario, double margin)
    : workspace_min_(scenario.workspace_min),
      workspace_max_(scenario.workspace_max),
      inflation_(scenario.robot_radius + margin) {
  KINOPLAN_CHECK(std::isfinite(margin) && margin >= 0) << "margin = " << margin;
  KINOPLAN_CHECK(std::isfinite(scenario.robot_radius) && scenario.robot_radius >= 0)
      << "robot_radius = " << scenario.robot_radius;
  KINOPLAN_CHECK((workspace_min_.array() < workspace_max_.array()).all())
      << "empty workspace";
  std::vector<Disc> discs;
  std::vector<RoundedBox> boxes;
  for (const Obstacle& o : scenario.obstacles) {
    if (const Circle* c = std::get_if<Circle>(&o.shape)) {
      KINOPLAN_CHECK(c->radius >= 0) << "circle radius " << c->radius;
      const double r = c->radius + inflation_;
      discs.push_back(Disc{c->center, r, r * r,
                           GridBox{c->center.x() - r, c->center.y() - r, c->center.x() + r,
                                   c->center.y() + r}});
      obstacles_.push_back(InflatedObstacle::Disc(c->center, r));
    } else {
      const Box& b = std::get<Box>(o.shape);
      KINOPLAN_CHECK((b.min.array() <= b.max.array()).all()) << "box with min > max";
      boxes.push_back(RoundedBox{b.min, b.max,
                                 GridBox{b.min.x() - inflation_, b.min.y() - inflation_,
                                         b.max.x() + inflation_, b.max.y() + inflation_}});
      obstacles_.push_back(InflatedObstacle::RoundedBox(b.min, b.max, inflation_));
    }
  }
  num_obstacles_ = static_cast<int>(obstacles_.size());
  // Exact duplicates decide every query alike: keep the first of each.
  std::vector<std::array<uint64_t, 3>> disc_keys;
  for (const Disc& d : discs) {
    disc_keys.push_back({Bits(d.center.x()), Bits(d.center.y()), Bits(d.radius)});
  }
  for (std::size_t i : FirstOccurrences(disc_keys)) discs_.push_back(discs[i]);
  std::vector<std::array<uint64_t, 4>> box_keys;
  for (const RoundedBox& b : boxes) {
    box_keys.push_back({Bits(b.lo.x()), Bits(b.lo.y()), Bits(b.hi.x()), Bits(b.hi.y())});
  }
  for (std::size_t i : FirstOccurrences(box_keys)) boxes_.push_back(boxes[i]);

  std::vector<GridBox> grid_boxes;
  grid_boxes.reserve(discs_.size() + boxes_.size());
  for (const Disc& d : discs_) grid_boxes.push_back(d.box);
  for (const RoundedBox& b : boxes_) grid_boxes.push_back(b.box);
  use_grid_ = discs_.size() + boxes_.size() > kScanUpTo;
  if (!use_grid_) return;
  grid_ = UniformGrid(
      GridBox{workspace_min_.x(), workspace_min_.y(), workspace_max_.x(), workspace_max_.y()},
      grid_boxes);
}

bool CollisionChecker::PointFree(const Eigen::Vector2d& p) const {
  // Written so that NaN compares as not free.
  if (!(p.x() > workspace_min_.x() && p.x() < workspace_max_.x() && p.y() > workspace_min_.y() &&
        p.y() < workspace_max_.y())) {
    return false;
  }
  auto hits_disc = [&](const Disc& d) { return (p - d.center).squaredNorm() <= d.radius_squared; };
  auto hits_box = [&](const RoundedBox& b) {
    return geometry::PointInRoundedBox(p, b.lo, b.hi, inflation_);
  };
  if (!use_grid_) return Scan(hits_disc, hits_box);
  const uint32_t nd = static_cast<uint32_t>(discs_.size());
  return !grid_.AnyInCellOf(
      p, [&](uint32_t id) { return id < nd ? hits_disc(discs_[id]) : hits_box(boxes_[id - nd]); });
}

bool CollisionChecker::SegmentInWorkspace(const Eigen::Vector2d& a,
                                          const Eigen::Vector2d& b) const {
  // The open workspace is convex: the segment stays inside iff both ends do.
  return a.x() > workspace_min_.x() && a.x() < workspace_max_.x() &&
         a.y() > workspace_min_.y() && a.y() < workspace_max_.y() &&
         b.x() > workspace_min_.x() && b.x() < workspace_max_.x() &&
         b.y() > workspace_min_.y() && b.y() < workspace_max_.y();
}

bool CollisionChecker::SegmentMisses(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                     absl::Span<const Disc> discs,
                                     absl::Span<const RoundedBox> boxes) const {
  const double min_x = std::min(a.x(), b.x()), max_x = std::max(a.x(), b.x());
  const double min_y = std::min(a.y(), b.y()), max_y = std::max(a.y(), b.y());
  // Closed boxes: an obstacle box that only touches the segment's box is
  // tested exactly.
  auto overlaps = [&](const GridBox& box) {
    return box.min_x <= max_x && box.max_x >= min_x && box.min_y <= max_y && box.max_y >= min_y;
  };
  auto hits_disc = [&](const Disc& d) {
    return overlaps(d.box) &&
           geometry::PointSegmentDistanceSquared(d.center, a, b) <= d.radius_squared;
  };
  auto hits_box = [&](const RoundedBox& r) {
    return overlaps(r.box) && geometry::SegmentTouchesRoundedBox(a, b, r.lo, r.hi, inflation_);
  };
  if (!use_grid_) {
    for (const Disc& d : discs) {
      if (hits_disc(d)) return false;
    }
    for (const RoundedBox& r : boxes) {
      if (hits_box(r)) return false;
    }
    return true;
  }
  const uint32_t nd = static_cast<uint32_t>(discs_.size());
  return !grid_.AnyAlongSegment(a, b, [&](uint32_t id) {
    return id < nd ? hits_disc(discs_[id]) : hits_box(boxes_[id - nd]);
  });
}

bool CollisionChecker::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return SegmentInWorkspace(a, b) && SegmentMisses(a, b, discs_, boxes_);
}

bool CollisionChecker::PathFree(absl::Span<const Eigen::Vector2d> points) const {
  if (points.empty()) return true;
  if (points.size() == 1) return PointFree(points[0]);
  // The open workspace is convex and every point ends a segment: all
  // segments lie in it iff all points do (NaN fails), tested once per point
  // instead of twice per segment (the same verdicts).
  bool inside = true;
  for (const Eigen::Vector2d& p : points) {
    inside &= p.x() > workspace_min_.x() && p.x() < workspace_max_.x() &&
              p.y() > workspace_min_.y() && p.y() < workspace_max_.y();
  }
  if (!inside) return false;
  // Without the grid, only the obstacles whose boxes meet the path's
  // bounding box can pass a segment's bounding-box test: each segment is
  // tested against those alone (the same verdicts, fewer tests), and a path
  // whose box meets none is free.
  Disc near_discs[kScanUpTo];
  RoundedBox near_boxes[kScanUpTo];
  absl::Span<const Disc> discs = discs_;
  absl::Span<const RoundedBox> boxes = boxes_;
  if (!use_grid_) {
    GridBox path{points[0].x(), points[0].y(), points[0].x(), points[0].y()};
    for (const Eigen::Vector2d& p : points) {
      path.min_x = std::min(path.min_x, p.x());
      path.max_x = std::max(path.max_x, p.x());
      path.min_y = std::min(path.min_y, p.y());
      path.max_y = std::max(path.max_y, p.y());
    }
    auto overlaps = [&](const GridBox& box) {
      return box.min_x <= path.max_x && box.max_x >= path.min_x && box.min_y <= path.max_y &&
             box.max_y >= path.min_y;
    };
    std::size_t nd = 0, nb = 0;
    for (const Disc& d : discs_) {
      if (overlaps(d.box)) near_discs[nd++] = d;
    }
    for (const RoundedBox& b : boxes_) {
      if (overlaps(b.box)) near_boxes[nb++] = b;
    }
    if (nd == 0 && nb == 0) return true;
    discs = absl::MakeConstSpan(near_discs, nd);
    boxes = absl::MakeConstSpan(near_boxes, nb);
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (!SegmentMisses(points[i], points[i + 1], discs, boxes)) return false;
  }
  return true;
}

double CollisionChecker::Clearance(const Eigen::Vector2d& p) const {
  // A NaN or infinite coordinate: every obstacle's term is +inf or finite
  // and a workspace side's is -inf (or the point is NaN): -inf either way.
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
    return -std::numeric_limits<double>::infinity();
  }
  double d = std::min(std::min(p.x() - workspace_min_.x(), workspace_max_.x() - p.x()),
                      std::min(p.y() - workspace_min_.y(), workspace_max_.y() - p.y()));
  if (!use_grid_) {
    for (const Disc& disc : discs_) d = std::min(d, (p - disc.center).norm() - disc.radius);
    for (const RoundedBox& b : boxes_) {
      d = std::min(d, geometry::SignedDistanceToBox(p, b.lo, b.hi) - inflation_);
    }
    return d;
  }
  // Every obstacle's term is >= the distance from p to its bounding box
  // (0 when p is inside the box), up to rounding far below the grid's slack:
  // an obstacle whose box is farther than d + slack cannot lower d.
  const double slack = grid_.slack();
  auto may_lower = [&](const GridBox& box) {
    const double dx = std::max({box.min_x - p.x(), 0.0, p.x() - box.max_x});
    const double dy = std::max({box.min_y - p.y(), 0.0, p.y() - box.max_y});
    if (dx == 0.0 && dy == 0.0) return true;
    const double bound = d + slack;
    return bound >= 0.0 && dx * dx + dy * dy <= bound * bound;
  };
  const uint32_t nd = static_cast<uint32_t>(discs_.size());
  grid_.VisitNearestFirst(
      p,
      [&](uint32_t id) {
        if (id < nd) {
          const Disc& disc = discs_[id];
          if (may_lower(disc.box)) d = std::min(d, (p - disc.center).norm() - disc.radius);
        } else {
          const RoundedBox& b = boxes_[id - nd];
          if (may_lower(b.box)) {
            d = std::min(d, geometry::SignedDistanceToBox(p, b.lo, b.hi) - inflation_);
          }
        }
      },
      [&](double lower_bound) { return lower_bound > d; });
  return d;
}

}  // namespace kinoplan
