#include "planning/neighbor_index.h"

#include <algorithm>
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
