// A uniform grid of square cells, each listing the ids of the boxes that
// overlap it: the broadphase of the CollisionChecker (collision_checker.h).
//
//   std::vector<GridBox> boxes = ...;                    // id = index
//   UniformGrid grid(workspace_box, boxes);
//   grid.AnyInCellOf(p, [&](uint32_t id) { return Hits(id, p); });
//   grid.AnyAlongSegment(a, b, [&](uint32_t id) { return Hits(id, a, b); });
//   double best = ...;
//   grid.VisitNearestFirst(p, [&](uint32_t id) { best = std::min(best, Term(id)); },
//                          [&](double lower_bound) { return lower_bound > best; });
//
// Contract (what the checker's exactness rests on):
//  - The grid covers `bounds` and every box. Each box is registered in every
//    cell that its box grown by slack() meets; slack() = 1e-9 x the grid's
//    coordinate scale, many orders above the rounding of any query, so a
//    point within rounding of a box always finds that box in its cell.
//  - AnyInCellOf(p, f): calls f(id) for the ids of p's cell (p clamped into
//    the grid) until f returns true; returns whether one did. Every box that
//    contains p (grown by slack()) is among them.
//  - AnyAlongSegment(a, b, f): the same over the cells the closed segment
//    [a, b] meets (column by column, each column's rows from the segment's
//    y-range there, all grown by slack(): a superset of the exact cell walk).
//    Every box within slack() of a point of the segment is offered. An id
//    can be offered more than once (a box in several cells): f must be a
//    pure test.
//  - VisitNearestFirst(p, visit, done): visits p's cell, then the rings of
//    cells around it (Chebyshev distance 1, 2, ...), calling visit(id) for
//    their ids (again possibly more than once); after each ring it calls
//    done(lb), where lb is a lower bound (already less slack()) on the
//    distance from p to every box not yet offered, and stops when done
//    returns true or every cell was visited. p must be finite.
//  - Immutable after construction; queries do not allocate.
//
// Cell size: the median of the boxes' larger sides (about one obstacle per
// cell for obstacles of one size), but at least sqrt(area / (4 n + 64)) so
// that there are at most about 4 n + 64 cells, and doubled until the ids
// stored number at most 16 n + 65536 (huge boxes, e.g. long walls, would
// otherwise be listed in very many cells). Build: O(n log n) time, O(n)
// memory. A point query costs the ids of one cell; a segment the cells it
// crosses (length / cell + 2 columns) and their ids; VisitNearestFirst the
// rings up to the distance at which `done` stops it. For obstacles of
// similar size spread over the workspace none of this grows with n.
#ifndef KINOPLAN_COLLISION_UNIFORM_GRID_H_
#define KINOPLAN_COLLISION_UNIFORM_GRID_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "absl/types/span.h"

namespace kinoplan {

// A closed axis-aligned box (min <= max, finite).
struct GridBox {
  double min_x, min_y, max_x, max_y;
};

class UniformGrid {
 public:
  // `bounds` non-empty (min < max), every box finite with min <= max
  // (KINOPLAN_CHECK); box i gets id i.
  UniformGrid(const GridBox& bounds, absl::Span<const GridBox> boxes);
  // One empty cell (every query finds nothing).
  UniformGrid() : cell_begin_(2, 0) {}

  template <typename F>
  bool AnyInCellOf(const Eigen::Vector2d& p, F&& f) const {
    return AnyInCell(Column(p.x()), Row(p.y()), f);
  }

  template <typename F>
  bool AnyAlongSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, F&& f) const {
    const double lo_x = std::min(a.x(), b.x()), hi_x = std::max(a.x(), b.x());
    const double lo_y = std::min(a.y(), b.y()), hi_y = std::max(a.y(), b.y());
    const int c0 = Column(lo_x - slack_), c1 = Column(hi_x + slack_);
    // Per column only when the segment spans several and its slope is
    // finite; otherwise every column gets the segment's whole y-range.
    const double dx = b.x() - a.x();
    const double s = dx != 0.0 ? (b.y() - a.y()) / dx : 0.0;
    const bool sloped = c0 != c1 && dx != 0.0 && std::isfinite(s);
    for (int c = c0; c <= c1; ++c) {
      double ylo = lo_y, yhi = hi_y;
      if (sloped) {
        // The segment's y over the column's x-range (grown by the slack),
        // clipped to the segment: y is linear in x, so its extremes are at
        // the ends.
        const double xl = std::max(lo_x, min_x_ + c * cell_ - slack_);
        const double xr = std::min(hi_x, min_x_ + (c + 1) * cell_ + slack_);
        if (xl <= xr) {
          const double y1 = a.y() + (xl - a.x()) * s, y2 = a.y() + (xr - a.x()) * s;
          ylo = std::max(lo_y, std::min(y1, y2));
          yhi = std::min(hi_y, std::max(y1, y2));
        }
      }
      const int r0 = Row(ylo - slack_), r1 = Row(yhi + slack_);
      for (int r = r0; r <= r1; ++r) {
        if (AnyInCell(c, r, f)) return true;
      }
    }
    return false;
  }

  template <typename Visit, typename Done>
  void VisitNearestFirst(const Eigen::Vector2d& p, Visit&& visit, Done&& done) const {
    const int ci = Column(p.x()), cj = Row(p.y());
    auto visit_cell = [&](int c, int r) {
      for (uint32_t k = cell_begin_[Index(c, r)], e = cell_begin_[Index(c, r) + 1]; k < e; ++k) {
        visit(ids_[k]);
      }
    };
    visit_cell(ci, cj);
    for (int k = 1;; ++k) {
      // The block of rings 0 .. k - 1 visited so far: columns ci - k + 1 ..
      // ci + k - 1, rows cj - k + 1 .. cj + k - 1. Every box not offered
      // lies beyond one of its sides that are not the grid's edge.
      const int i0 = ci - k + 1, i1 = ci + k - 1, j0 = cj - k + 1, j1 = cj + k - 1;
      double lb = std::numeric_limits<double>::infinity();
      if (i0 > 0) lb = std::min(lb, std::max(0.0, p.x() - (min_x_ + i0 * cell_)));
      if (i1 < nx_ - 1) lb = std::min(lb, std::max(0.0, (min_x_ + (i1 + 1) * cell_) - p.x()));
      if (j0 > 0) lb = std::min(lb, std::max(0.0, p.y() - (min_y_ + j0 * cell_)));
      if (j1 < ny_ - 1) lb = std::min(lb, std::max(0.0, (min_y_ + (j1 + 1) * cell_) - p.y()));
      if (lb == std::numeric_limits<double>::infinity()) return;  // all visited
      if (done(lb - slack_)) return;
      // Ring k, clipped to the grid.
      const int c_lo = std::max(ci - k, 0), c_hi = std::min(ci + k, nx_ - 1);
      if (cj - k >= 0) {
        for (int c = c_lo; c <= c_hi; ++c) visit_cell(c, cj - k);
      }
      if (cj + k < ny_) {
        for (int c = c_lo; c <= c_hi; ++c) visit_cell(c, cj + k);
      }
      const int r_lo = std::max(cj - k + 1, 0), r_hi = std::min(cj + k - 1, ny_ - 1);
      if (ci - k >= 0) {
        for (int r = r_lo; r <= r_hi; ++r) visit_cell(ci - k, r);
      }
      if (ci + k < nx_) {
        for (int r = r_lo; r <= r_hi; ++r) visit_cell(ci + k, r);
      }
    }
  }

  // Grown-by margin of the registration, also taken off VisitNearestFirst's
  // lower bounds: 1e-9 x (largest |coordinate| of the grid + its size).
  double slack() const { return slack_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  double cell_size() const { return cell_; }
  // Ids stored over all cells (a box counts once per cell it is listed in).
  int64_t num_entries() const { return static_cast<int64_t>(ids_.size()); }

 private:
  // Cell index of a coordinate, clamped into [0, n - 1]; monotone in x.
  static int Clamp(double f, int n) {
    if (!(f > 0.0)) return 0;  // also NaN
    if (f >= n - 1) return n - 1;
    return static_cast<int>(f);
  }
  int Column(double x) const { return Clamp(std::floor((x - min_x_) * inv_cell_), nx_); }
  int Row(double y) const { return Clamp(std::floor((y - min_y_) * inv_cell_), ny_); }
  std::size_t Index(int c, int r) const { return static_cast<std::size_t>(r) * nx_ + c; }

  template <typename F>
  bool AnyInCell(int c, int r, F& f) const {
    const std::size_t i = Index(c, r);
    for (uint32_t k = cell_begin_[i], e = cell_begin_[i + 1]; k < e; ++k) {
      if (f(ids_[k])) return true;
    }
    return false;
  }

  double min_x_ = 0, min_y_ = 0;  // the grid's lower-left corner
  double cell_ = 1, inv_cell_ = 1;
  double slack_ = 0;
  int nx_ = 1, ny_ = 1;
  // Compressed rows: the ids of cell i are ids_[cell_begin_[i] .. cell_begin_[i + 1]).
  std::vector<uint32_t> cell_begin_;
  std::vector<uint32_t> ids_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_COLLISION_UNIFORM_GRID_H_
