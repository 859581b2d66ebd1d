#include "steering/double_integrator_free_time.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace kinoplan::di {
namespace {

double J(double w, double k1, double k2, double k3, double T) {
  return w * T + k1 / T + k2 / (T * T) + k3 / (T * T * T);
}

// The quartic w (T - r1)(T - r2)(T - r3)(T + r1 + r2 + r3) has no cubic term,
// so it is f for some (k1, k2, k3) with k1, k3 > 0: three positive roots.
void ThreeRootCoefficients(double w, double r1, double r2, double r3, double* k1, double* k2,
                           double* k3) {
  const double r4 = -(r1 + r2 + r3);
  const double e2 = r1 * r2 + r1 * r3 + r1 * r4 + r2 * r3 + r2 * r4 + r3 * r4;
  const double e3 = r1 * r2 * r3 + r1 * r2 * r4 + r1 * r3 * r4 + r2 * r3 * r4;
  const double e4 = r1 * r2 * r3 * r4;
  // f = w (T^4 + e2 T^2 - e3 T + e4) = w T^4 - k1 T^2 - 2 k2 T - 3 k3.
  *k1 = -w * e2;
  *k2 = w * e3 / 2.0;
  *k3 = -w * e4 / 3.0;
}

TEST(FreeTimeTest, ThreeRootsGiveBothLocalMinima) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    double r[3] = {u(rng), u(rng), u(rng)};
    std::sort(r, r + 3);
    if (r[1] - r[0] < 0.05 * r[1] || r[2] - r[1] < 0.05 * r[2]) continue;
    const double w = std::exp(u(rng) - 5.0);
    double k1, k2, k3;
    ThreeRootCoefficients(w, r[0], r[1], r[2], &k1, &k2, &k3);
    ASSERT_GT(k1, 0);
    ASSERT_GT(k3, 0);
    const FreeTimeCandidates c = FreeTimeLocalMinima(w, k1, k2, k3);
    ASSERT_EQ(c.count, 2) << r[0] << " " << r[1] << " " << r[2];
    EXPECT_NEAR(c.time[0], r[0], 1e-10 * r[2]);
    EXPECT_NEAR(c.time[1], r[2], 1e-10 * r[2]);
  }
}

TEST(FreeTimeTest, GlobalMinimumMatchesDenseScan) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> lg(-6.0, 6.0), sg(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double w = std::exp(lg(rng));
    const double k1 = trial % 7 == 0 ? 0.0 : std::exp(lg(rng));
    const double k3 = std::exp(lg(rng));
    // |k2| <= 2 sqrt(k1 k3) for every energy (Cauchy-Schwarz); go beyond too.
    const double k2 = 2.5 * sg(rng) * std::sqrt(k1 * k3);
    const FreeTimeCandidates c = FreeTimeLocalMinima(w, k1, k2, k3);
    ASSERT_GE(c.count, 1);
    double best = std::numeric_limits<double>::infinity(), t_best = 0;
    for (int j = 0; j < c.count; ++j) {
      ASSERT_GT(c.time[j], 0.0);
      // Each candidate is a stationary point: dJ/dT = f / T^4 ~ 0.
      const double T = c.time[j];
      const double f = ((w * T * T - k1) * T - 2 * k2) * T - 3 * k3;
      const double scale = w * T * T * T * T + k1 * T * T + 2 * std::abs(k2) * T + 3 * k3;
      EXPECT_LE(std::abs(f), 1e-12 * scale);
      const double v = J(w, k1, k2, k3, T);
      if (v < best) best = v, t_best = T;
    }
    // No sample of a wide log grid is below the reported minimum.
    for (int k = -3000; k <= 3000; ++k) {
      const double T = t_best * std::pow(10.0, k / 1000.0);
      ASSERT_GE(J(w, k1, k2, k3, T), best - 1e-12 * std::abs(best))
          << "w=" << w << " k1=" << k1 << " k2=" << k2 << " k3=" << k3 << " T=" << T;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

TEST(FreeTimeTest, DegenerateCases) {
  // J = w T + k1 / T.
  FreeTimeCandidates c = FreeTimeLocalMinima(4.0, 9.0, 0.0, 0.0);
  ASSERT_EQ(c.count, 1);
  EXPECT_DOUBLE_EQ(c.time[0], 1.5);
  // J = w T + k3 / T^3: T^4 = 3 k3 / w.
  c = FreeTimeLocalMinima(2.0, 0.0, 0.0, 6.0);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR(c.time[0], std::pow(9.0, 0.25), 1e-15);
  // Zero energy: J = w T, minimum at T = 0.
  c = FreeTimeLocalMinima(1.0, 0.0, 0.0, 0.0);
  ASSERT_EQ(c.count, 1);
  EXPECT_EQ(c.time[0], 0.0);
}

TEST(FreeTimeTest, ScaleFree) {
  // J(T; w, s^2 k1, s^3 k2, s^4 k3) = s J(T/s; w, k1, k2, k3): roots scale by s.
  const double w = 1.3, k1 = 2.0, k2 = -1.7, k3 = 0.9;
  const FreeTimeCandidates base = FreeTimeLocalMinima(w, k1, k2, k3);
  for (double s : {1e-8, 1e-4, 1e4, 1e8}) {
    const FreeTimeCandidates c =
        FreeTimeLocalMinima(w, s * s * k1, s * s * s * k2, s * s * s * s * k3);
    ASSERT_EQ(c.count, base.count);
    for (int j = 0; j < c.count; ++j) EXPECT_NEAR(c.time[j], s * base.time[j], 1e-13 * s);
  }
}

// FreeTimeLocalMinimaBatch equals FreeTimeLocalMinima bit for bit: three
// well-separated and nearly double roots, one root, k2 = k3 = 0, k2 = 0,
// huge and tiny scales, every length across the lane width.
TEST(FreeTimeTest, BatchEqualsScalarBitForBit) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.1, 10.0), sign(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 5);
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = trial % 23;
    const double w = std::exp(u(rng) - 5.0);
    std::vector<double> k1(n), k2(n), k3(n);
    for (int i = 0; i < n; ++i) {
      switch (kind(rng)) {
        case 0: {  // three roots, possibly nearly double
          double r[3] = {u(rng), u(rng), u(rng)};
          std::sort(r, r + 3);
          if (i % 2 == 0) r[1] = r[0] * (1 + 1e-7);
          ThreeRootCoefficients(w, r[0], r[1], r[2], &k1[i], &k2[i], &k3[i]);
          break;
        }
        case 1:  // k2 = k3 = 0
          k1[i] = u(rng);
          k2[i] = k3[i] = 0.0;
          break;
        case 2:  // k2 = 0
          k1[i] = u(rng);
          k2[i] = 0.0;
          k3[i] = u(rng);
          break;
        case 3: {  // huge or tiny
          const double s = std::pow(10.0, 40.0 * sign(rng));
          k1[i] = s * u(rng);
          k2[i] = s * sign(rng);
          k3[i] = s * u(rng);
          break;
        }
        default:
          k1[i] = u(rng) * u(rng);
          k2[i] = 10.0 * sign(rng);
          k3[i] = u(rng);
          break;
      }
    }
    std::vector<FreeTimeCandidates> batch(n);
    FreeTimeLocalMinimaBatch(w, k1, k2, k3, absl::MakeSpan(batch));
    for (int i = 0; i < n; ++i) {
      const FreeTimeCandidates c = FreeTimeLocalMinima(w, k1[i], k2[i], k3[i]);
      ASSERT_EQ(batch[i].count, c.count) << i;
      for (int j = 0; j < c.count; ++j) {
        ASSERT_EQ(std::memcmp(&batch[i].time[j], &c.time[j], sizeof(double)), 0)
            << "lane " << i << " w=" << w << " k1=" << k1[i] << " k2=" << k2[i]
            << " k3=" << k3[i] << ": " << batch[i].time[j] << " vs " << c.time[j];
      }
    }
  }
}

}  // namespace
}  // namespace kinoplan::di
