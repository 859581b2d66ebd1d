#include "base/golden_section.h"

#include <cmath>
#include <cstdio>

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

TEST(BrentTest, FindsSmoothMinimaInFewEvaluations) {
  struct Case {
    double (*f)(double);
    double lo, hi, minimiser;
  };
  const Case cases[] = {
      {[](double s) { return (s - 1.3) * (s - 1.3); }, 0.0, 3.0, 1.3},
      {[](double s) { return std::cos(s); }, 2.0, 4.5, M_PI},
      {[](double s) { return std::exp(s) - 3.0 * s; }, -1.0, 4.0, std::log(3.0)},
      // Squared distance to a point along a circular arc: the steering's use.
      {[](double s) {
         const double dx = std::cos(s) - 0.2, dy = std::sin(s) - 0.9;
         return dx * dx + dy * dy;
       },
       0.0, 2.0, std::atan2(0.9, 0.2)},
  };
  for (const Case& c : cases) {
    int brent = 0, golden = 0;
    double f_min = 0;
    const double u = BrentMinimize(
        [&](double s) {
          ++brent;
          return c.f(s);
        },
        c.lo, c.hi, 1e-6 * (c.hi - c.lo), 100, &f_min);
    const double t = GoldenSectionMinimize(
        [&](double s) {
          ++golden;
          return c.f(s);
        },
        c.lo, c.hi, 1e-6 * (c.hi - c.lo), 0.0, 100);
    EXPECT_NEAR(u, c.minimiser, 1e-6 * (c.hi - c.lo)) << c.minimiser;
    EXPECT_NEAR(t, c.minimiser, 1e-6 * (c.hi - c.lo)) << c.minimiser;
    EXPECT_EQ(f_min, c.f(u));
    std::printf("minimiser %.6f: Brent %d evaluations, golden section %d\n", c.minimiser, brent,
                golden);
    EXPECT_LE(brent, 12) << c.minimiser;
    EXPECT_LT(brent, golden / 2) << c.minimiser;
  }
}

TEST(BrentTest, KinksAndMinimaAtAnEnd) {
  int n = 0;
  const auto kink = [&](double s) {
    ++n;
    return std::abs(s - 7.0);
  };
  // Within abs_tol / 2 + 3e-8 |x| of the minimiser.
  EXPECT_NEAR(BrentMinimize(kink, 0.0, 10.0, 1e-8, 200), 7.0, 0.5e-8 + 3e-8 * 7.0);
  EXPECT_LT(n, 200);
  double f_min;
  const double lo = BrentMinimize([](double s) { return s; }, 2.0, 5.0, 1e-9, 200, &f_min);
  EXPECT_NEAR(lo, 2.0, 0.5e-9 + 3e-8 * 2.0);
  EXPECT_GT(lo, 2.0);  // never an end
  EXPECT_EQ(f_min, lo);
  EXPECT_NEAR(BrentMinimize([](double s) { return -s; }, 2.0, 5.0, 1e-9, 200), 5.0,
              0.5e-9 + 3e-8 * 5.0);
}

TEST(BrentTest, StopsAtTheEvaluationCap) {
  for (int cap = 1; cap <= 5; ++cap) {
    int n = 0;
    BrentMinimize(
        [&](double s) {
          ++n;
          return std::cos(s);
        },
        2.0, 4.5, 0.0, cap);
    EXPECT_EQ(n, cap);
  }
}

}  // namespace
}  // namespace kinoplan
