#include "steering/double_integrator_tpbvp.h"

#include <cmath>
#include <limits>
#include <random>

#include "dynamics/double_integrator.h"
#include "gtest/gtest.h"
#include "steering/double_integrator_test_util.h"

namespace kinoplan::di {
namespace {

using testing::BruteForceMinimum;
using testing::GramianCostAtTime;
using testing::IntegrateRk4;
using testing::QuadratureCost;
using testing::RandomState;
using testing::RandomWeights;
using testing::ScaledErr;

template <class T>
class TpbvpTest : public ::testing::Test {};
template <int N>
struct Dim {
  static constexpr int D = N;
};
using Dims = ::testing::Types<Dim<2>, Dim<3>>;
TYPED_TEST_SUITE(TpbvpTest, Dims);

// A random problem: positions and velocities at `scale`, random R and w.
template <int D>
struct Problem {
  typename DoubleIntegrator<D>::State x0, x1;
  typename DoubleIntegrator<D>::Control r;
  double w;
  double size() const { return std::max(x0.cwiseAbs().maxCoeff(), x1.cwiseAbs().maxCoeff()); }
};
template <int D>
Problem<D> RandomProblem(std::mt19937_64& rng, double pos = 5.0, double vel = 2.0) {
  Problem<D> p;
  p.x0 = RandomState<D>(rng, pos, vel);
  p.x1 = RandomState<D>(rng, pos, vel);
  p.r = RandomWeights<D>(rng, 0.1, 10.0);
  p.w = std::exp(std::uniform_real_distribution<double>(std::log(0.05), std::log(20.0))(rng));
  return p;
}

TYPED_TEST(TpbvpTest, ControlMeetsTheBoundaryConditions) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const Problem<D> p = RandomProblem<D>(rng);
    const Arc<D> arc = SolveTpbvp<D>(p.x0, p.x1, p.r, p.w);
    ASSERT_TRUE(arc.feasible());
    ASSERT_GT(arc.duration, 0.0);
    // The exact flow of the linear control, and RK4 (exact for this cubic
    // trajectory up to rounding), both end at x1.
    const auto exact = DoubleIntegrator<D>::PropagateExact(p.x0, arc.u0, arc.u1, arc.duration);
    EXPECT_LT(ScaledErr(exact, p.x1, p.size()), 1e-9) << trial;
    EXPECT_LT(ScaledErr(IntegrateRk4<D>(arc, 200), p.x1, p.size()), 1e-9) << trial;
    // StateAt agrees with RK4 halfway.
    Arc<D> half = arc;
    half.duration = 0.5 * arc.duration;
    half.u1 = arc.ControlAt(half.duration);
    EXPECT_LT(ScaledErr(IntegrateRk4<D>(half, 100), arc.StateAt(half.duration), p.size()),
              1e-9);
  }
}

TYPED_TEST(TpbvpTest, CostIsTheIntegralOfTheRunningCost) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const Problem<D> p = RandomProblem<D>(rng);
    const Arc<D> arc = SolveTpbvp<D>(p.x0, p.x1, p.r, p.w);
    const double numeric = QuadratureCost<D>(arc, p.r, p.w);
    EXPECT_NEAR(arc.cost, numeric, 1e-9 * numeric) << trial;
    double T = 0;
    EXPECT_EQ(TpbvpCost<D>(p.x0, p.x1, p.r, p.w, &T), arc.cost);
    EXPECT_EQ(T, arc.duration);
  }
}

TYPED_TEST(TpbvpTest, ArrivalTimeIsTheGlobalMinimum) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Problem<D> p = RandomProblem<D>(rng);
    double T = 0;
    const double J = TpbvpCost<D>(p.x0, p.x1, p.r, p.w, &T);
    ASSERT_GT(T, 0.0);
    auto at = [&](double t) { return TpbvpCostAtTime<D>(p.x0, p.x1, p.r, p.w, t); };
    EXPECT_DOUBLE_EQ(at(T), J);
    EXPECT_GT(at(T * (1 + 1e-3)), J) << trial;
    EXPECT_GT(at(T * (1 - 1e-3)), J) << trial;
    // Independent check: the Gramian form, minimised by brute force.
    auto gram = [&](double t) { return GramianCostAtTime<D>(p.x0, p.x1, p.r, p.w, t); };
    EXPECT_NEAR(gram(T), J, 1e-9 * J);
    double t_brute = 0;
    const double brute = BruteForceMinimum(gram, 1e-4 * T, 1e4 * T, &t_brute);
    EXPECT_NEAR(brute, J, 1e-9 * J) << trial;
    EXPECT_GE(brute, J * (1 - 1e-12)) << trial;
    EXPECT_NEAR(t_brute, T, 1e-4 * T) << trial;
  }
}

TYPED_TEST(TpbvpTest, FromEqualsToCostsNothing) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(4);
  for (double vel : {0.0, 1.0}) {
    const Problem<D> p = RandomProblem<D>(rng, 3.0, vel);
    double T = -1;
    EXPECT_EQ(TpbvpCost<D>(p.x0, p.x0, p.r, p.w, &T), 0.0);
    EXPECT_EQ(T, 0.0);
    const Arc<D> arc = SolveTpbvp<D>(p.x0, p.x0, p.r, p.w);
    EXPECT_EQ(arc.cost, 0.0);
    EXPECT_EQ(arc.duration, 0.0);
    EXPECT_EQ(arc.StateAt(1.0), p.x0);
  }
}

TYPED_TEST(TpbvpTest, NearlyEqualMovingStates) {
  // From (0, v = 1) to (eps, v): coasting arrives at T = eps for cost w eps.
  // To (-eps, v) (behind): a loop, J ~ w T + 12 r v^2 / T, so J* ~ 2 sqrt(12)
  // at T* ~ sqrt(12), not ~0: T = 0 is an isolated solution.
  constexpr int D = TypeParam::D;
  typename DoubleIntegrator<D>::State x0 = DoubleIntegrator<D>::State::Zero();
  x0[D] = 1.0;
  typename DoubleIntegrator<D>::State x1 = x0;
  const typename DoubleIntegrator<D>::Control r = DoubleIntegrator<D>::Control::Ones();
  double T = 0;
  x1[0] = 1e-12;
  // J'' ~ 24 r v^2 / T^3 is huge here: one ulp of T (2e-28) moves J by ~5e-19,
  // so the cost is only good to ~1e-6 relative (inherent in doubles).
  EXPECT_NEAR(TpbvpCost<D>(x0, x1, r, 1.0, &T), 1e-12, 1e-18);
  EXPECT_NEAR(T, 1e-12, 1e-24);
  x1[0] = -1e-12;
  EXPECT_NEAR(TpbvpCost<D>(x0, x1, r, 1.0, &T), 2 * std::sqrt(12.0), 1e-9);
  EXPECT_NEAR(T, std::sqrt(12.0), 1e-9);
}

TYPED_TEST(TpbvpTest, NoTimeCostHasNoOptimum) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(5);
  const Problem<D> p = RandomProblem<D>(rng);
  double T = 0;
  EXPECT_EQ(TpbvpCost<D>(p.x0, p.x1, p.r, 0.0, &T), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(SolveTpbvp<D>(p.x0, p.x1, p.r, 0.0).feasible());
  EXPECT_EQ(TpbvpCost<D>(p.x0, p.x0, p.r, 0.0, &T), 0.0);
}

// Exact identities of J* = min_T J(T) (derived from the closed form
// J(T) = w T + sum r (12 a^2/T^3 - 12 a s/T^2 + (3 s^2 + dv^2)/T)):
//  (1) w: J*(w, R) = w J*(1, R / w), same T*.
//  (2) time: positions x sigma^2, velocities x sigma  ==>  J* x sigma, T* x sigma.
//  (3) R: J*(w, k R; p, v) = J*(w, R; sqrt(k) p, sqrt(k) v), same T*.
TYPED_TEST(TpbvpTest, WeightsAndScalingActAsTheorySays) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 200; ++trial) {
    const Problem<D> p = RandomProblem<D>(rng);
    double T = 0, T2 = 0;
    const double J = TpbvpCost<D>(p.x0, p.x1, p.r, p.w, &T);
    // (1)
    const double J1 = TpbvpCost<D>(p.x0, p.x1, p.r / p.w, 1.0, &T2);
    EXPECT_NEAR(J, p.w * J1, 1e-12 * J);
    EXPECT_NEAR(T, T2, 1e-10 * T);
    // (2)
    for (double sigma : {1e-3, 0.1, 7.0, 1e3}) {
      auto x0 = p.x0, x1 = p.x1;
      x0.template head<D>() *= sigma * sigma;
      x1.template head<D>() *= sigma * sigma;
      x0.template tail<D>() *= sigma;
      x1.template tail<D>() *= sigma;
      const double Js = TpbvpCost<D>(x0, x1, p.r, p.w, &T2);
      EXPECT_NEAR(Js, sigma * J, 1e-11 * sigma * J) << sigma;
      EXPECT_NEAR(T2, sigma * T, 1e-9 * sigma * T) << sigma;
    }
    // (3)
    const double k = std::exp(std::uniform_real_distribution<double>(-3, 3)(rng));
    const double Jk = TpbvpCost<D>(p.x0, p.x1, k * p.r, p.w, &T2);
    double T3 = 0;
    const double Js =
        TpbvpCost<D>(std::sqrt(k) * p.x0, std::sqrt(k) * p.x1, p.r, p.w, &T3);
    EXPECT_NEAR(Jk, Js, 1e-11 * Jk);
    EXPECT_NEAR(T2, T3, 1e-9 * T2);
    // A larger time weight buys a shorter, more energetic arc.
    const double Jw = TpbvpCost<D>(p.x0, p.x1, p.r, 2 * p.w, &T2);
    EXPECT_LT(T2, T);
    EXPECT_GT(Jw, J);
    EXPECT_LT(Jw, 2 * J);
  }
}

TYPED_TEST(TpbvpTest, LargeAndTinyDistances) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(8);
  for (double pos : {1e-9, 1e-6, 1e-3, 1.0, 1e3, 1e6, 1e9}) {
    for (double vel : {0.0, 1e-3, 1.0, 1e3}) {
      for (int trial = 0; trial < 20; ++trial) {
        const Problem<D> p = RandomProblem<D>(rng, pos, vel);
        double T = 0;
        const double J = TpbvpCost<D>(p.x0, p.x1, p.r, p.w, &T);
        ASSERT_TRUE(std::isfinite(J) && J > 0) << pos << " " << vel;
        ASSERT_TRUE(std::isfinite(T) && T > 0);
        auto at = [&](double t) { return TpbvpCostAtTime<D>(p.x0, p.x1, p.r, p.w, t); };
        EXPECT_GT(at(T * (1 + 1e-3)), J) << pos << " " << vel;
        EXPECT_GT(at(T * (1 - 1e-3)), J) << pos << " " << vel;
        // Global over a wide grid.
        for (int k = -60; k <= 60; ++k) {
          EXPECT_GE(at(T * std::pow(10.0, k / 10.0)), J * (1 - 1e-12)) << pos << " " << vel;
        }
        const Arc<D> arc = SolveTpbvp<D>(p.x0, p.x1, p.r, p.w);
        const auto end = DoubleIntegrator<D>::PropagateExact(p.x0, arc.u0, arc.u1, T);
        EXPECT_LT(ScaledErr(end, p.x1, p.size()), 1e-9) << pos << " " << vel;
        EXPECT_NEAR(QuadratureCost<D>(arc, p.r, p.w), J, 1e-9 * J);
      }
    }
  }
}

TYPED_TEST(TpbvpTest, HugeProblemsAreSolvedRescaled) {
  // Beyond kRescaleAbove the k's would overflow the quartic; the identity
  // J(s^2 p, s v) = s J(p, v), T -> s T, must still hold.
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(9);
  for (double sigma : {1e40, 1e80, 1e140}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Problem<D> p = RandomProblem<D>(rng);
      double T = 0, Ts = 0;
      const double J = TpbvpCost<D>(p.x0, p.x1, p.r, p.w, &T);
      auto x0 = p.x0, x1 = p.x1;
      x0.template head<D>() *= sigma * sigma;
      x1.template head<D>() *= sigma * sigma;
      x0.template tail<D>() *= sigma;
      x1.template tail<D>() *= sigma;
      if (!x0.allFinite() || !x1.allFinite()) continue;
      const double Js = TpbvpCost<D>(x0, x1, p.r, p.w, &Ts);
      EXPECT_NEAR(Js / sigma, J, 1e-11 * J) << sigma;
      EXPECT_NEAR(Ts / sigma, T, 1e-9 * T) << sigma;
      const Arc<D> arc = SolveTpbvp<D>(x0, x1, p.r, p.w);
      EXPECT_EQ(arc.cost, Js);
      const auto end = DoubleIntegrator<D>::PropagateExact(x0, arc.u0, arc.u1, arc.duration);
      EXPECT_LT(ScaledErr(end, x1, std::max(x0.cwiseAbs().maxCoeff(), x1.cwiseAbs().maxCoeff())),
                1e-9);
    }
  }
}

TYPED_TEST(TpbvpTest, NonFiniteInputIsInfeasible) {
  constexpr int D = TypeParam::D;
  std::mt19937_64 rng(10);
  Problem<D> p = RandomProblem<D>(rng);
  p.x0[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(TpbvpCost<D>(p.x0, p.x1, p.r, p.w), std::numeric_limits<double>::infinity());
  p.x0[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(TpbvpCost<D>(p.x0, p.x1, p.r, p.w), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(SolveTpbvp<D>(p.x0, p.x1, p.r, p.w).feasible());
}

}  // namespace
}  // namespace kinoplan::di
