#include "base/golden_section.h"

#include <cmath>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

TEST(GoldenSectionTest, FindsTheMinimumOfAParabola) {
  int evaluations = 0;
  const auto f = [&](double s) {
    ++evaluations;
    return (s - 1.3) * (s - 1.3);
  };
  const double t = GoldenSectionMinimize(f, 0.0, 3.0, 1e-10, 0.0, 200);
  EXPECT_NEAR(t, 1.3, 1e-9);
  // 2 initial evaluations + one per iteration; the bracket shrinks by 0.618.
  EXPECT_LT(evaluations, 2 + 60);
}

TEST(GoldenSectionTest, StopsAtTheIterationCapAndAtTheRelativeTolerance) {
  const auto f = [](double s) { return std::abs(s - 7.0); };
  // One iteration: the bracket [0, 10] becomes [0, 10 g] or [10 (1-g), 10].
  const double t1 = GoldenSectionMinimize(f, 0.0, 10.0, 0.0, 0.0, 1);
  EXPECT_NEAR(t1, 0.5 * (10.0 * (1.0 - 0.5 * (std::sqrt(5.0) - 1.0)) + 10.0), 1e-12);
  const double t2 = GoldenSectionMinimize(f, 0.0, 10.0, 0.0, 1e-3, 1000);
  EXPECT_NEAR(t2, 7.0, 1e-2);
  EXPECT_GT(std::abs(t2 - 7.0), 1e-9);  // stopped early, not at the exact minimiser
}

TEST(GoldenSectionTest, MinimumAtTheBracketEnd) {
  const auto f = [](double s) { return s; };
  EXPECT_NEAR(GoldenSectionMinimize(f, 2.0, 5.0, 1e-12, 0.0, 200), 2.0, 1e-9);
}

}  // namespace
}  // namespace kinoplan
