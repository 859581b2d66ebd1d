#include "planning/neighbor_index.h"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "planning/sampler.h"

namespace kinoplan {
namespace {

std::vector<int> BruteRadius(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& q,
                             double r) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    if ((pts[i] - q).squaredNorm() <= r * r) out.push_back(i);
  }
  return out;
}

TEST(NeighborIndex, RadiusAndNearestMatchBruteForce) {
  Rng rng(7);
  for (double cell : {0.3, 1.0, 2.5, 50.0}) {
    NeighborIndex index({0, 0}, {20, 10}, cell);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 2000; ++i) {
      // Some points outside the box: they must still be found.
      const Eigen::Vector2d p(UniformIn(&rng, -2, 22), UniformIn(&rng, -2, 12));
      pts.push_back(p);
      index.Insert(i, p);
      if (i % 97 == 0) {  // queries interleaved with inserts (RRT* use)
        const Eigen::Vector2d q(UniformIn(&rng, -3, 23), UniformIn(&rng, -3, 13));
        std::vector<int> got;
        index.Radius(q, cell * 1.3, &got);
        EXPECT_EQ(got, BruteRadius(pts, q, cell * 1.3));
      }
    }
    EXPECT_EQ(index.size(), 2000);
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector2d q(UniformIn(&rng, -3, 23), UniformIn(&rng, -3, 13));
      for (double r : {0.0, 0.1, 0.7, 1.9, 4.0}) {
        std::vector<int> got;
        index.Radius(q, r, &got);
        EXPECT_EQ(got, BruteRadius(pts, q, r)) << "cell " << cell << " r " << r;
      }
      int brute = 0;
      for (int i = 1; i < static_cast<int>(pts.size()); ++i) {
        if ((pts[i] - q).squaredNorm() < (pts[brute] - q).squaredNorm()) brute = i;
      }
      EXPECT_EQ(index.Nearest(q), brute);
    }
  }
}

TEST(NeighborIndex, RegridKeepsEveryAnswer) {
  // RRT*'s use: inserts interleaved with queries, the cells shrunk at every
  // doubling; each answer equals brute force and the other grid's.
  Rng rng(11);
  NeighborIndex regridded({0, 0}, {20, 10}, std::numeric_limits<double>::infinity());
  NeighborIndex fine({0, 0}, {20, 10}, 1e-4);  // the 2^20-cell cap
  std::vector<Eigen::Vector2d> pts;
  double cell = 20;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d p(UniformIn(&rng, -1, 21), UniformIn(&rng, -1, 11));
    pts.push_back(p);
    regridded.Insert(i, p);
    fine.Insert(i, p);
    if ((i & (i + 1)) == 0) {  // i + 1 a power of two
      cell *= 0.7;
      regridded.Regrid(cell);
      EXPECT_NEAR(regridded.cell_size(), cell, 1e-12);
      EXPECT_EQ(regridded.size(), i + 1);
    }
    const Eigen::Vector2d q(UniformIn(&rng, -2, 22), UniformIn(&rng, -2, 12));
    for (double r : {0.0, cell, 3 * cell, 30.0}) {
      std::vector<int> a, b;
      regridded.Radius(q, r, &a);
      fine.Radius(q, r, &b);
      EXPECT_EQ(a, BruteRadius(pts, q, r)) << i << " r " << r;
      EXPECT_EQ(a, b);
    }
    EXPECT_EQ(regridded.Nearest(q), fine.Nearest(q));
  }
  const double before = regridded.cell_size();
  regridded.Regrid(before);  // same cells: nothing moves
  EXPECT_EQ(regridded.cell_size(), before);
  EXPECT_EQ(regridded.size(), 3000);
}

TEST(NeighborIndex, IdsInsertedInAnyOrderComeOutAscending) {
  // Cells are kept sorted by id (the query merges their runs): inserts in a
  // shuffled order, with regrids between them, give the brute-force answer.
  Rng rng(11);
  const int n = 1500;
  std::vector<Eigen::Vector2d> pts(n);
  for (Eigen::Vector2d& p : pts) p = {UniformIn(&rng, 0, 10), UniformIn(&rng, 0, 10)};
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  NeighborIndex index({0, 0}, {10, 10}, 2.0);
  std::vector<Eigen::Vector2d> inserted(n, Eigen::Vector2d::Constant(1e9));
  for (int k = 0; k < n; ++k) {
    index.Insert(order[k], pts[order[k]]);
    inserted[order[k]] = pts[order[k]];
    if (k == n / 3) index.Regrid(0.7);
    if (k % 50 == 0 || k == n - 1) {
      const Eigen::Vector2d q(UniformIn(&rng, 0, 10), UniformIn(&rng, 0, 10));
      for (double r : {0.5, 1.5, 3.0}) {
        std::vector<int> got;
        index.Radius(q, r, &got);
        EXPECT_EQ(got, BruteRadius(inserted, q, r)) << "after " << k + 1 << " r " << r;
      }
    }
  }
}

TEST(NeighborIndex, SparseAndNegativeIdsTakeTheMergeAndStillComeOutAscending) {
  // Ids far apart (a bitmap of them would be huge) or negative: the query
  // merges the cells' runs; dense ids take the bitmap. Same answers.
  Rng rng(5);
  for (int scale : {1, 1000, -3}) {
    NeighborIndex index({0, 0}, {10, 10}, 1.0);
    std::vector<Eigen::Vector2d> pts(800);
    for (int i = 0; i < 800; ++i) {
      pts[i] = {UniformIn(&rng, 0, 10), UniformIn(&rng, 0, 10)};
      index.Insert(scale * i, pts[i]);
    }
    for (int k = 0; k < 100; ++k) {
      const Eigen::Vector2d q(UniformIn(&rng, 0, 10), UniformIn(&rng, 0, 10));
      for (double r : {0.4, 1.0, 2.5}) {
        std::vector<int> want;
        for (int i : BruteRadius(pts, q, r)) want.push_back(scale * i);
        std::sort(want.begin(), want.end());
        std::vector<int> got;
        index.Radius(q, r, &got);
        EXPECT_EQ(got, want) << "scale " << scale << " r " << r;
      }
    }
  }
}

TEST(NeighborIndex, EmptyAndExactBoundary) {
  NeighborIndex index({0, 0}, {1, 1}, 0.5);
  EXPECT_EQ(index.Nearest({0.5, 0.5}), -1);
  std::vector<int> out = {42};
  index.Radius({0.5, 0.5}, 1.0, &out);
  EXPECT_TRUE(out.empty());
  index.Insert(3, {0.0, 0.0});
  index.Insert(1, {0.5, 0.0});
  index.Radius({0.0, 0.0}, 0.5, &out);  // closed ball: distance exactly r is in
  EXPECT_EQ(out, (std::vector<int>{1, 3}));  // ascending ids
  EXPECT_EQ(index.Nearest({0.26, 0.0}), 1);
}

}  // namespace
}  // namespace kinoplan
