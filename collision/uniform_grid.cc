#include "collision/uniform_grid.h"

#include <algorithm>
#include <cmath>

#include "base/check.h"

namespace kinoplan {

UniformGrid::UniformGrid(const GridBox& bounds, absl::Span<const GridBox> boxes) {
  auto finite_box = [](const GridBox& b) {
    return std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.max_x) &&
           std::isfinite(b.max_y);
  };
  KINOPLAN_CHECK(finite_box(bounds) && bounds.min_x < bounds.max_x && bounds.min_y < bounds.max_y)
      << "empty or non-finite grid bounds";
  KINOPLAN_CHECK(boxes.size() < (uint64_t{1} << 27)) << boxes.size() << " boxes";
  GridBox g = bounds;
  for (const GridBox& b : boxes) {
    KINOPLAN_CHECK(finite_box(b) && b.min_x <= b.max_x && b.min_y <= b.max_y)
        << "empty or non-finite box";
    g.min_x = std::min(g.min_x, b.min_x);
    g.min_y = std::min(g.min_y, b.min_y);
    g.max_x = std::max(g.max_x, b.max_x);
    g.max_y = std::max(g.max_y, b.max_y);
  }
  const double width = g.max_x - g.min_x, height = g.max_y - g.min_y;
  const double scale = std::max({std::abs(g.min_x), std::abs(g.min_y), std::abs(g.max_x),
                                 std::abs(g.max_y)}) +
                       width + height;
  slack_ = 1e-9 * scale;
  // The grid is grown by the slack so that grown boxes stay inside it.
  min_x_ = g.min_x - slack_;
  min_y_ = g.min_y - slack_;
  const double w = width + 2 * slack_, h = height + 2 * slack_;

  const double n = static_cast<double>(boxes.size());
  double cell = std::sqrt(w * h / (4 * n + 64));
  if (!boxes.empty()) {
    std::vector<double> sides(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      sides[i] = std::max(boxes[i].max_x - boxes[i].min_x, boxes[i].max_y - boxes[i].min_y);
    }
    std::nth_element(sides.begin(), sides.begin() + sides.size() / 2, sides.end());
    cell = std::max(cell, sides[sides.size() / 2]);
  }
  // Skinny grids: at most 2 (4 n + 64) cells whatever the aspect ratio.
  while (std::ceil(w / cell) * std::ceil(h / cell) > 2 * (4 * n + 64)) cell *= 2;
  // Box i spans these cells (with its slack).
  auto span = [&](const GridBox& b, double c, int nx, int ny, int out[4]) {
    const double inv = 1.0 / c;
    out[0] = Clamp(std::floor((b.min_x - slack_ - min_x_) * inv), nx);
    out[1] = Clamp(std::floor((b.min_y - slack_ - min_y_) * inv), ny);
    out[2] = Clamp(std::floor((b.max_x + slack_ - min_x_) * inv), nx);
    out[3] = Clamp(std::floor((b.max_y + slack_ - min_y_) * inv), ny);
  };
  for (;;) {
    const int nx = std::max(1, static_cast<int>(std::ceil(w / cell)));
    const int ny = std::max(1, static_cast<int>(std::ceil(h / cell)));
    double entries = 0;
    int s[4];
    for (const GridBox& b : boxes) {
      span(b, cell, nx, ny, s);
      entries += static_cast<double>(s[2] - s[0] + 1) * (s[3] - s[1] + 1);
    }
    if (entries <= 16 * n + 65536 || (nx == 1 && ny == 1)) {
      nx_ = nx;
      ny_ = ny;
      break;
    }
    cell *= 2;
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;

  // Counting sort of (cell, id) pairs into compressed rows, ids ascending
  // within a cell.
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  cell_begin_.assign(cells + 1, 0);
  int s[4];
  for (const GridBox& b : boxes) {
    span(b, cell_, nx_, ny_, s);
    for (int r = s[1]; r <= s[3]; ++r) {
      for (int c = s[0]; c <= s[2]; ++c) ++cell_begin_[Index(c, r) + 1];
    }
  }
  for (std::size_t i = 0; i < cells; ++i) cell_begin_[i + 1] += cell_begin_[i];
  ids_.resize(cell_begin_[cells]);
  std::vector<uint32_t> next(cell_begin_.begin(), cell_begin_.end() - 1);
  for (std::size_t id = 0; id < boxes.size(); ++id) {
    span(boxes[id], cell_, nx_, ny_, s);
    for (int r = s[1]; r <= s[3]; ++r) {
      for (int c = s[0]; c <= s[2]; ++c) ids_[next[Index(c, r)]++] = static_cast<uint32_t>(id);
    }
  }
}

}  // namespace kinoplan
