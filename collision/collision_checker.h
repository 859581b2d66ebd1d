// Collision queries against a scenario's obstacles and workspace bounds.
//
//   absl::StatusOr<Scenario> s = LoadScenario("data/scenarios/di_forest.json");
//   CollisionChecker checker(*s);                 // or CollisionChecker(*s, /*margin=*/0.05)
//   checker.PointFree({1, 1});                    // true
//   checker.SegmentFree({1, 1}, {6, 6});          // false: crosses the circle at (4, 4)
//   checker.PathFree(positions);                  // each consecutive pair as a segment
//   checker.StatesFree(trajectory.x, system.position_indices());  // full states' positions
//   double d = checker.Clearance({1, 1});         // signed distance, > 0 when free
//   for (const InflatedObstacle& o : checker.obstacles())        // per obstacle, with
//     o.SignedDistance(p);                                       // derivatives
//
// The robot is a disc of radius robot_radius, its centre is the position
// (System::Position). Obstacles are inflated by
// inflation = robot_radius + margin: a circle (c, r) becomes the closed disc
// (c, r + inflation); a box [lo, hi] becomes the closed rounded box
// {p : dist(p, [lo, hi]) <= inflation} (the Minkowski sum, NOT the box grown
// by `inflation` — its corners are arcs). The workspace [min, max] bounds the
// centre and is not shrunk.
//
// A point is FREE when it lies strictly inside the workspace and strictly
// outside every inflated obstacle: touching an obstacle or the workspace
// boundary is a collision. Non-finite points are never free. A segment
// {a + t (b - a) : t in [0, 1]} is free when all its points are; this is
// decided exactly (closest-point distances and slab clipping, no sampling,
// see collision/geometry.h), up to floating-point rounding within a few ulps
// of a boundary. Overlapping obstacles are fine.
//
// Cost: up to 16 distinct obstacles every query tests them all (one
// bounding-box reject test per obstacle before the exact segment test;
// PathFree first keeps the obstacles whose boxes meet the whole path's
// bounding box and tests each segment against those only).
// Beyond, a broadphase (collision/uniform_grid.h, a uniform grid over the
// workspace and the inflated obstacles' bounding boxes, built once in the
// constructor in O(n log n)) hands each query only the obstacles near it:
// PointFree tests the obstacles of the point's cell, SegmentFree those of the
// cells the segment crosses (after today's bounding-box reject test), and
// Clearance searches rings of cells outwards from the point and stops when no
// unvisited obstacle can be nearer than the best found, so it stays exact.
// The narrow phase is the exact test above. For obstacles of similar size
// spread over the workspace the cost does not grow with their number
// (collision_benchmark: 10 or 100,000 obstacles cost about the same); it
// grows where many obstacles crowd the same cells, and Clearance far from
// every obstacle walks the empty cells up to the nearest one or the
// workspace side. Obstacles that are exact duplicates (the same inflated
// shape, bit for bit) are registered once. The answers are those of testing
// every obstacle (the equivalence test checks them against that scan):
// the same booleans and the same Clearance values (the minimum is taken over
// a subset that provably contains the minimiser; only the sign of a zero
// could differ). Queries do not allocate and the checker is immutable after
// construction, so it can be shared between threads.
#ifndef KINOPLAN_COLLISION_COLLISION_CHECKER_H_
#define KINOPLAN_COLLISION_COLLISION_CHECKER_H_

#include <array>
#include <iterator>
#include <vector>

#include "Eigen/Core"
#include "absl/types/span.h"
#include "collision/inflated_obstacle.h"
#include "collision/scenario.h"
#include "collision/uniform_grid.h"

namespace kinoplan {

class CollisionChecker {
 public:
  // `scenario` must be valid (as LoadScenario returns it); `margin` >= 0 and
  // finite inflates every obstacle further (planners may use a small one);
  // both are checked with KINOPLAN_CHECK. The checker copies what it needs.
  explicit CollisionChecker(const Scenario& scenario, double margin = 0.0);

  // True when `p` is free (see above).
  bool PointFree(const Eigen::Vector2d& p) const;

  // True when every point of the closed segment [a, b] is free (a == b is
  // the point a). Exact geometry.
  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  // A polyline: true when each consecutive pair is a free segment. A single
  // point is PointFree; an empty path is free (there is nothing to check).
  bool PathFree(absl::Span<const Eigen::Vector2d> points) const;

  // The same for a sequence of full states (e.g. Trajectory::x, any range
  // of Eigen vectors) whose position is at `position_indices`
  // (System::position_indices()): consecutive positions as segments, as
  // PathFree. The segments are chords of the true curve: sample edges
  // densely enough for that.
  template <typename StateRange>
  bool StatesFree(const StateRange& states, const std::array<int, 2>& position_indices) const {
    const auto n = std::size(states);
    if (n == 0) return true;
    const int ix = position_indices[0], iy = position_indices[1];
    auto it = std::begin(states);
    Eigen::Vector2d prev((*it)[ix], (*it)[iy]);
    if (n == 1) return PointFree(prev);
    for (++it; it != std::end(states); ++it) {
      const Eigen::Vector2d next((*it)[ix], (*it)[iy]);
      if (!SegmentFree(prev, next)) return false;
      prev = next;
    }
    return true;
  }

  // Signed distance from `p` to the nearest inflated obstacle or workspace
  // boundary: > 0 when free (then it is the exact Euclidean distance to the
  // nearest forbidden point), <= 0 in collision. Inside, it is the minimum
  // of the per-obstacle signed distances and of the distances to the
  // workspace sides (negative outside the workspace), which is >= the true
  // signed distance to a union of overlapping obstacles. 1-Lipschitz.
  // PointFree(p) == (Clearance(p) > 0) except within rounding of a boundary.
  double Clearance(const Eigen::Vector2d& p) const;

  const Eigen::Vector2d& workspace_min() const { return workspace_min_; }
  const Eigen::Vector2d& workspace_max() const { return workspace_max_; }
  // The inflated obstacles in file order, with their signed distances;
  // Clearance(p) is the minimum of theirs and the workspace sides'.
  const std::vector<InflatedObstacle>& obstacles() const { return obstacles_; }

  // robot_radius + margin: how far every obstacle is inflated.
  double inflation() const { return inflation_; }
  int num_obstacles() const { return num_obstacles_; }

 private:
  struct Disc {
    Eigen::Vector2d center;
    double radius;          // inflated
    double radius_squared;  // inflated, squared
    GridBox box;            // bounding box of the inflated disc
  };
  struct RoundedBox {
    Eigen::Vector2d lo, hi;  // the box as written; rounded by inflation_
    GridBox box;             // bounding box of the rounded box
  };

  Eigen::Vector2d workspace_min_, workspace_max_;
  double inflation_;
  // The distinct circles and boxes (duplicates dropped), each in file order
  // of their first occurrence; every obstacle is in obstacles_.
  std::vector<Disc> discs_;
  std::vector<RoundedBox> boxes_;
  std::vector<InflatedObstacle> obstacles_;  // file order, duplicates kept
  int num_obstacles_ = 0;
  // Up to this many distinct obstacles every query scans them all: faster
  // than the grid there (collision_benchmark on di_forest's 12: segment
  // 12 ns scanned, 28 ns through a one-cell grid).
  static constexpr std::size_t kScanUpTo = 16;

  // True when no hit_disc(discs_[i]) nor hit_box(boxes_[i]) (the scan).
  template <typename DiscTest, typename BoxTest>
  bool Scan(const DiscTest& hit_disc, const BoxTest& hit_box) const {
    for (const Disc& d : discs_) {
      if (hit_disc(d)) return false;
    }
    for (const RoundedBox& b : boxes_) {
      if (hit_box(b)) return false;
    }
    return true;
  }

  // Both ends strictly inside the workspace (NaN: false).
  bool SegmentInWorkspace(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Whether the segment misses every obstacle: without the grid, those of
  // `discs` and `boxes` (all of them, or a subset that holds every one whose
  // box meets the segment's); with it, the grid's (the spans unused).
  bool SegmentMisses(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     absl::Span<const Disc> discs, absl::Span<const RoundedBox> boxes) const;

  // More than kScanUpTo distinct obstacles: the broadphase, where id
  // i < discs_.size() is discs_[i], else boxes_[i - discs_.size()].
  bool use_grid_ = false;
  UniformGrid grid_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_COLLISION_COLLISION_CHECKER_H_
