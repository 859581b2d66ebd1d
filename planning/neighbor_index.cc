#include "planning/neighbor_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "base/check.h"

namespace kinoplan {
namespace {

// std::merge of two ascending runs without its data-dependent branch (which
// run gives the next id is a coin flip for the branch predictor; the ids are
// distinct, so the result is the same).
void MergeRuns(const int* a, const int* a_end, const int* b, const int* b_end, int* out) {
  while (a < a_end && b < b_end) {
    const bool take_b = *b < *a;
    *out++ = take_b ? *b : *a;
    a += !take_b;
    b += take_b;
  }
  out = std::copy(a, a_end, out);
  std::copy(b, b_end, out);
}

}  // namespace

NeighborIndex::NeighborIndex(const Eigen::Vector2d& min, const Eigen::Vector2d& max,
                             double cell_size)
    : min_(min), extent_(max - min) {
  KINOPLAN_CHECK((max.array() >= min.array()).all() && min.allFinite() && max.allFinite());
  Layout(ClampedCell(cell_size));
}

double NeighborIndex::ClampedCell(double cell_size) const {
  KINOPLAN_CHECK(cell_size > 0) << cell_size;  // +inf allowed
  // A cell wider than the box holds all of it: clamp a huge (or infinite)
  // size to the box's larger side (the grid geometry never changes a
  // query's answer, only its cost).
  const double span = extent_.maxCoeff();
  double cell = span > 0 ? std::min(cell_size, span) : (std::isfinite(cell_size) ? cell_size : 1.0);
  // Cap the grid at 2^20 cells: a tiny radius in a big workspace must not
  // exhaust memory (cells just hold more points then).
  while ((std::floor(extent_.x() / cell) + 1) * (std::floor(extent_.y() / cell) + 1) >
         (1 << 20)) {
    cell *= 2;
  }
  return cell;
}

void NeighborIndex::Layout(double cell) {
  cell_ = cell;
  nx_ = static_cast<int>(std::floor(extent_.x() / cell_)) + 1;
  ny_ = static_cast<int>(std::floor(extent_.y() / cell_)) + 1;
  cells_.assign(static_cast<size_t>(nx_) * ny_, {});
}

void NeighborIndex::Regrid(double cell_size) {
  const double cell = ClampedCell(cell_size);
  if (cell == cell_) return;
  std::vector<std::vector<Item>> old = std::move(cells_);
  Layout(cell);
  for (const std::vector<Item>& c : old) {
    for (const Item& it : c) cells_[CellY(it.p.y()) * nx_ + CellX(it.p.x())].push_back(it);
  }
  for (std::vector<Item>& c : cells_) {  // keep every cell sorted by id
    std::stable_sort(c.begin(), c.end(), [](const Item& a, const Item& b) { return a.id < b.id; });
  }
}

int NeighborIndex::CellX(double x) const {
  const double c = std::floor((x - min_.x()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int NeighborIndex::CellY(double y) const {
  const double c = std::floor((y - min_.y()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(ny_ - 1)));
}

void NeighborIndex::Insert(int id, const Eigen::Vector2d& position) {
  KINOPLAN_CHECK(position.allFinite());
  // Each cell stays sorted by id (callers insert ascending ids: push_back).
  std::vector<Item>& c = cells_[CellY(position.y()) * nx_ + CellX(position.x())];
  if (c.empty() || c.back().id <= id) {
    c.push_back({id, position});
  } else {
    c.insert(std::upper_bound(c.begin(), c.end(), id,
                              [](int v, const Item& it) { return v < it.id; }),
             Item{id, position});
  }
  min_id_ = count_ == 0 ? id : std::min(min_id_, id);
  max_id_ = count_ == 0 ? id : std::max(max_id_, id);
  ++count_;
}

void NeighborIndex::Radius(const Eigen::Vector2d& query, double r,
                           std::vector<int>* out) const {
  KINOPLAN_CHECK(out != nullptr && r >= 0);
  out->clear();
  const double r2 = r * r;
  // Clamped cell ranges: points outside the box live in border cells, and
  // clamping the query range the same way keeps them reachable.
  const int x0 = CellX(query.x() - r), x1 = CellX(query.x() + r);
  const int y0 = CellY(query.y() - r), y1 = CellY(query.y() + r);
  // Room for every point of the block, then a branch-free scan (the
  // distance test is a coin flip for the branch predictor): each id is
  // written and kept only when within r.
  size_t block = 0;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) block += Cell(cx, cy).size();
  }
  // Few possible ids: a bitmap of them after the block (words of 32 ids);
  // otherwise twice the room, the second half being the merge buffer.
  const size_t words = max_id_ >= 0 ? static_cast<size_t>(max_id_) / 32 + 1 : 0;
  const bool bitmap = count_ > 0 && min_id_ >= 0 && words <= block + 16;
  out->resize(bitmap ? block + words : 2 * block);
  int* o = out->data();
  size_t kept = 0;
  // Each cell's kept ids are an ascending run (cells are sorted by id).
  constexpr int kMaxRuns = 16;
  size_t bound[kMaxRuns + 1];
  int runs = 0;
  const int cells = (x1 - x0 + 1) * (y1 - y0 + 1);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (cells <= kMaxRuns) bound[runs++] = kept;
      for (const Item& it : Cell(cx, cy)) {
        o[kept] = it.id;
        kept += (it.p - query).squaredNorm() <= r2;
      }
    }
  }
  if (bitmap) {
    // int and uint32_t may alias (signed / unsigned of one type).
    uint32_t* bits = reinterpret_cast<uint32_t*>(o + block);
    std::fill(bits, bits + words, 0u);
    for (size_t j = 0; j < kept; ++j) bits[o[j] >> 5] |= 1u << (o[j] & 31);
    size_t k = 0;
    for (size_t w = 0; w < words; ++w) {
      for (uint32_t x = bits[w]; x != 0; x &= x - 1) {
        o[k++] = static_cast<int>(w * 32 + __builtin_ctz(x));
      }
    }
    out->resize(kept);
    return;
  }
  if (cells > kMaxRuns) {
    out->resize(kept);
    std::sort(out->begin(), out->end());
    return;
  }
  bound[runs] = kept;
  // Bottom-up merge of the runs, ping-ponging between the two halves.
  int* src = o;
  int* dst = o + block;
  while (runs > 1) {
    int m = 0;
    for (int j = 0; j < runs; j += 2) {
      const size_t b = bound[j], e = bound[std::min(j + 2, runs)];
      if (j + 1 < runs) {
        MergeRuns(src + b, src + bound[j + 1], src + bound[j + 1], src + e, dst + b);
      } else {
        std::copy(src + b, src + e, dst + b);
      }
      bound[m++] = b;
    }
    bound[m] = kept;
    runs = m;
    std::swap(src, dst);
  }
  if (src != o) std::copy(src, src + kept, o);
  out->resize(kept);
}

int NeighborIndex::Nearest(const Eigen::Vector2d& query) const {
  if (count_ == 0) return -1;
  const int qx = CellX(query.x()), qy = CellY(query.y());
  double best2 = std::numeric_limits<double>::infinity();
  int best = -1;
  // Rings of cells around the query's cell. After scanning ring k, every
  // unscanned point is at least (k * cell - offset) away, where offset is the
  // query's distance into its own cell; stop when that exceeds the best.
  const double fx = query.x() - (min_.x() + qx * cell_);
  const double fy = query.y() - (min_.y() + qy * cell_);
  const double offset = std::max({std::abs(fx), std::abs(fy), std::abs(cell_ - fx),
                                  std::abs(cell_ - fy)});
  const int max_ring = std::max(nx_, ny_);
  for (int k = 0; k <= max_ring; ++k) {
    for (int cy = qy - k; cy <= qy + k; ++cy) {
      if (cy < 0 || cy >= ny_) continue;
      const bool edge_row = (cy == qy - k || cy == qy + k);
      for (int cx = qx - k; cx <= qx + k; cx += (edge_row || k == 0) ? 1 : 2 * k) {
        if (cx < 0 || cx >= nx_) continue;
        for (const Item& it : Cell(cx, cy)) {
          const double d2 = (it.p - query).squaredNorm();
          if (d2 < best2 || (d2 == best2 && it.id < best)) {
            best2 = d2;
            best = it.id;
          }
        }
      }
    }
    const double bound = k * cell_ - offset;
    if (best >= 0 && bound > 0 && bound * bound > best2) break;
  }
  return best;
}

}  // namespace kinoplan
