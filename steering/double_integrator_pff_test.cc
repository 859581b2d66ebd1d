#include "steering/double_integrator_pff.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "dynamics/double_integrator.h"
#include "gtest/gtest.h"
#include "steering/double_integrator_test_util.h"
#include "steering/double_integrator_tpbvp.h"

namespace kinoplan::di {
namespace {

using testing::BruteForceMinimum;
using testing::GramianCostAtTime;
using testing::IntegrateRk4;
using testing::QuadratureCost;
using testing::RandomState;
using testing::RandomWeights;
using testing::ScaledErr;

// D axes, the positions of the first K fixed.
template <int N, int M>
struct DimK {
  static constexpr int D = N;
  static constexpr int K = M;
};
template <class T>
class PffTest : public ::testing::Test {};
using Dims = ::testing::Types<DimK<2, 2>, DimK<3, 3>, DimK<3, 2>>;
TYPED_TEST_SUITE(PffTest, Dims);

template <int D, int K>
struct Problem {
  typename DoubleIntegrator<D>::State x0;
  Eigen::Matrix<double, K, 1> p1;
  typename DoubleIntegrator<D>::Control r;
  double w;
  double size() const { return std::max(x0.cwiseAbs().maxCoeff(), p1.cwiseAbs().maxCoeff()); }
};
template <int D, int K>
Problem<D, K> RandomProblem(std::mt19937_64& rng, double pos = 5.0, double vel = 2.0) {
  Problem<D, K> p;
  p.x0 = RandomState<D>(rng, pos, vel);
  p.p1 = RandomState<D>(rng, pos, vel).template head<K>();
  p.r = RandomWeights<D>(rng, 0.1, 10.0);
  p.w = std::exp(std::uniform_real_distribution<double>(std::log(0.05), std::log(20.0))(rng));
  return p;
}

TYPED_TEST(PffTest, ControlMeetsTheBoundaryConditions) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    const Arc<D> arc = SolvePff<D, K>(p.x0, p.p1, p.r, p.w);
    ASSERT_TRUE(arc.feasible());
    ASSERT_GT(arc.duration, 0.0);
    EXPECT_EQ(arc.to.template head<K>(), p.p1);  // exactly the target
    const auto exact = DoubleIntegrator<D>::PropagateExact(p.x0, arc.u0, arc.u1, arc.duration);
    const auto rk4 = IntegrateRk4<D>(arc, 200);
    EXPECT_LT(ScaledErr(exact, arc.to, p.size()), 1e-9) << trial;
    EXPECT_LT(ScaledErr(rk4, arc.to, p.size()), 1e-9) << trial;
    EXPECT_LT(ScaledErr(Eigen::Matrix<double, K, 1>(rk4.template head<K>()), p.p1, p.size()),
              1e-9);
    // Transversality: lambda_v(T) = 0, i.e. u(T) = 0.
    EXPECT_EQ(arc.u1, DoubleIntegrator<D>::Control::Zero());
    // Free axes coast.
    for (int i = K; i < D; ++i) EXPECT_EQ(arc.u0[i], 0.0);
  }
}

TYPED_TEST(PffTest, CostIsTheIntegralOfTheRunningCost) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 300; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    const Arc<D> arc = SolvePff<D, K>(p.x0, p.p1, p.r, p.w);
    const double numeric = QuadratureCost<D>(arc, p.r, p.w);
    EXPECT_NEAR(arc.cost, numeric, 1e-9 * numeric) << trial;
    double T = 0;
    EXPECT_EQ((PffCost<D, K>(p.x0, p.p1, p.r, p.w, &T)), arc.cost);
    EXPECT_EQ(T, arc.duration);
  }
}

TYPED_TEST(PffTest, ArrivalTimeIsTheGlobalMinimum) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    double T = 0;
    const double J = PffCost<D, K>(p.x0, p.p1, p.r, p.w, &T);
    auto at = [&](double t) { return PffCostAtTime<D, K>(p.x0, p.p1, p.r, p.w, t); };
    EXPECT_GT(at(T * (1 + 1e-3)), J) << trial;
    EXPECT_GT(at(T * (1 - 1e-3)), J) << trial;
    double t_brute = 0;
    const double brute = BruteForceMinimum(at, 1e-4 * T, 1e4 * T, &t_brute);
    EXPECT_GE(brute, J * (1 - 1e-12)) << trial;
    EXPECT_NEAR(brute, J, 1e-9 * J);
  }
}

// J_pff = min over the final velocity (and free positions) of J_full: below
// the full TPBVP to any end state at the target position, and equal to it at
// the end state it chose (the paper's claim).
TYPED_TEST(PffTest, BelowTheFullTpbvpToEveryFinalVelocity) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    const double J = PffCost<D, K>(p.x0, p.p1, p.r, p.w);
    for (int k = 0; k < 100; ++k) {
      typename DoubleIntegrator<D>::State x1 = RandomState<D>(rng, 5.0, k < 50 ? 0.5 : 5.0);
      x1.template head<K>() = p.p1;
      const double full = TpbvpCost<D>(p.x0, x1, p.r, p.w);
      EXPECT_GT(full, J) << trial << " " << k;
    }
  }
}

TYPED_TEST(PffTest, EndStateRoundTripsThroughTheFullTpbvp) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    const Arc<D> pff = SolvePff<D, K>(p.x0, p.p1, p.r, p.w);
    const Arc<D> full = SolveTpbvp<D>(p.x0, pff.to, p.r, p.w);
    EXPECT_NEAR(full.cost, pff.cost, 1e-9 * pff.cost) << trial;
    EXPECT_NEAR(full.duration, pff.duration, 1e-9 * pff.duration) << trial;
    // The same trajectory: controls and states along it.
    const double scale = p.size() / pff.duration / pff.duration + pff.u0.cwiseAbs().maxCoeff();
    for (int k = 0; k <= 10; ++k) {
      const double t = pff.duration * k / 10.0;
      EXPECT_LT(ScaledErr(full.ControlAt(t), pff.ControlAt(t), scale), 1e-8) << trial;
      EXPECT_LT(ScaledErr(full.StateAt(t), pff.StateAt(t), p.size()), 1e-9) << trial;
    }
    // And the Gramian form of the full TPBVP at T* agrees.
    EXPECT_NEAR(GramianCostAtTime<D>(p.x0, pff.to, p.r, p.w, pff.duration), pff.cost,
                1e-9 * pff.cost);
  }
}

TYPED_TEST(PffTest, SamePositionCostsNothing) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(6);
  const auto p = RandomProblem<D, K>(rng);
  const Eigen::Matrix<double, K, 1> here = p.x0.template head<K>();
  double T = -1;
  EXPECT_EQ((PffCost<D, K>(p.x0, here, p.r, p.w, &T)), 0.0);
  EXPECT_EQ(T, 0.0);
  const Arc<D> arc = SolvePff<D, K>(p.x0, here, p.r, p.w);
  EXPECT_EQ(arc.cost, 0.0);
  EXPECT_EQ(arc.duration, 0.0);
  EXPECT_EQ(arc.to, p.x0);
  // No time cost: no optimum unless already there.
  EXPECT_EQ((PffCost<D, K>(p.x0, p.p1, p.r, 0.0)), std::numeric_limits<double>::infinity());
  EXPECT_FALSE((SolvePff<D, K>(p.x0, p.p1, p.r, 0.0).feasible()));
}

TYPED_TEST(PffTest, TheClosedFormForOneAxis) {
  // Start at rest: J(T) = w T + 3 r a^2 / T^3, T* = (9 r a^2 / w)^(1/4).
  constexpr int D = TypeParam::D, K = TypeParam::K;
  typename DoubleIntegrator<D>::State x0 = DoubleIntegrator<D>::State::Zero();
  Eigen::Matrix<double, K, 1> p1 = Eigen::Matrix<double, K, 1>::Zero();
  p1[0] = 2.0;
  typename DoubleIntegrator<D>::Control r = DoubleIntegrator<D>::Control::Ones();
  r[0] = 3.0;
  const double w = 0.5;
  double T = 0;
  const double J = PffCost<D, K>(x0, p1, r, w, &T);
  const double t_star = std::pow(9 * 3.0 * 4.0 / w, 0.25);
  EXPECT_NEAR(T, t_star, 1e-14 * t_star);
  EXPECT_NEAR(J, w * t_star + 3 * 3.0 * 4.0 / std::pow(t_star, 3), 1e-14 * J);
  // = (4/3) w T*.
  EXPECT_NEAR(J, 4.0 / 3.0 * w * t_star, 1e-14 * J);
}

// Identities as for the TPBVP: J*(w, R) = w J*(1, R/w); positions x sigma^2
// and velocities x sigma scale J* and T* by sigma.
TYPED_TEST(PffTest, WeightsAndScalingActAsTheorySays) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = RandomProblem<D, K>(rng);
    double T = 0, T2 = 0;
    const double J = PffCost<D, K>(p.x0, p.p1, p.r, p.w, &T);
    const double J1 = PffCost<D, K>(p.x0, p.p1, p.r / p.w, 1.0, &T2);
    EXPECT_NEAR(J, p.w * J1, 1e-12 * J);
    EXPECT_NEAR(T, T2, 1e-10 * T);
    for (double sigma : {1e-3, 0.1, 7.0, 1e3}) {
      auto x0 = p.x0;
      x0.template head<D>() *= sigma * sigma;
      x0.template tail<D>() *= sigma;
      const Eigen::Matrix<double, K, 1> p1 = sigma * sigma * p.p1;
      const double Js = PffCost<D, K>(x0, p1, p.r, p.w, &T2);
      EXPECT_NEAR(Js, sigma * J, 1e-11 * sigma * J) << sigma;
      EXPECT_NEAR(T2, sigma * T, 1e-9 * sigma * T) << sigma;
    }
    // Weighting axis 0 more makes it cost more, never less.
    auto r = p.r;
    r[0] *= 4;
    EXPECT_GE((PffCost<D, K>(p.x0, p.p1, r, p.w)), J);
  }
}

TYPED_TEST(PffTest, LargeAndTinyDistances) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(8);
  for (double pos : {1e-9, 1e-6, 1e-3, 1.0, 1e3, 1e6, 1e9}) {
    for (double vel : {0.0, 1e-3, 1.0, 1e3}) {
      for (int trial = 0; trial < 20; ++trial) {
        const auto p = RandomProblem<D, K>(rng, pos, vel);
        double T = 0;
        const double J = PffCost<D, K>(p.x0, p.p1, p.r, p.w, &T);
        ASSERT_TRUE(std::isfinite(J) && J > 0) << pos << " " << vel;
        auto at = [&](double t) { return PffCostAtTime<D, K>(p.x0, p.p1, p.r, p.w, t); };
        EXPECT_GT(at(T * (1 + 1e-3)), J) << pos << " " << vel;
        EXPECT_GT(at(T * (1 - 1e-3)), J) << pos << " " << vel;
        for (int k = -60; k <= 60; ++k) {
          EXPECT_GE(at(T * std::pow(10.0, k / 10.0)), J * (1 - 1e-12)) << pos << " " << vel;
        }
        const Arc<D> arc = SolvePff<D, K>(p.x0, p.p1, p.r, p.w);
        const auto end = DoubleIntegrator<D>::PropagateExact(p.x0, arc.u0, arc.u1, T);
        EXPECT_LT(ScaledErr(end, arc.to, p.size()), 1e-9) << pos << " " << vel;
        EXPECT_NEAR(QuadratureCost<D>(arc, p.r, p.w), J, 1e-9 * J);
      }
    }
  }
}

TYPED_TEST(PffTest, HugeProblemsAreSolvedRescaled) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(9);
  for (double sigma : {1e40, 1e80, 1e140}) {
    for (int trial = 0; trial < 50; ++trial) {
      const auto p = RandomProblem<D, K>(rng);
      double T = 0, Ts = 0;
      const double J = PffCost<D, K>(p.x0, p.p1, p.r, p.w, &T);
      auto x0 = p.x0;
      x0.template head<D>() *= sigma * sigma;
      x0.template tail<D>() *= sigma;
      const Eigen::Matrix<double, K, 1> p1 = (sigma * sigma) * p.p1;
      if (!x0.allFinite() || !p1.allFinite()) continue;
      const double Js = PffCost<D, K>(x0, p1, p.r, p.w, &Ts);
      EXPECT_NEAR(Js / sigma, J, 1e-11 * J) << sigma;
      EXPECT_NEAR(Ts / sigma, T, 1e-9 * T) << sigma;
      const Arc<D> arc = SolvePff<D, K>(x0, p1, p.r, p.w);
      EXPECT_EQ(arc.cost, Js);
      EXPECT_EQ(arc.to.template head<K>(), p1);
    }
  }
}

TYPED_TEST(PffTest, NonFiniteInputIsInfeasible) {
  constexpr int D = TypeParam::D, K = TypeParam::K;
  std::mt19937_64 rng(10);
  auto p = RandomProblem<D, K>(rng);
  p.p1[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((PffCost<D, K>(p.x0, p.p1, p.r, p.w)), std::numeric_limits<double>::infinity());
  p.p1[0] = 0.0;
  p.x0[D] = std::numeric_limits<double>::infinity();
  EXPECT_EQ((PffCost<D, K>(p.x0, p.p1, p.r, p.w)), std::numeric_limits<double>::infinity());
  EXPECT_FALSE((SolvePff<D, K>(p.x0, p.p1, p.r, p.w).feasible()));
}

// PffCostBatch equals PffCost bit for bit (the same operations per lane):
// random geometries at several scales (one or two local minima in T),
// coincident positions, zero velocities, huge problems (rescaled),
// non-finite states (+inf), every batch length across the lane width and
// the chunk size, and w <= 0.
template <int D>
void ExpectBatchEqualsScalar(std::mt19937_64& rng, int columns, double pos, double vel,
                             double w) {
  using State = typename DoubleIntegrator<D>::State;
  const typename DoubleIntegrator<D>::Control r = RandomWeights<D>(rng, 0.2, 5.0);
  const Eigen::Vector2d target(std::uniform_real_distribution<double>(-pos, pos)(rng),
                               std::uniform_real_distribution<double>(-pos, pos)(rng));
  Eigen::MatrixXd from(2 * D, columns);
  std::uniform_int_distribution<int> kind(0, 9);
  for (int i = 0; i < columns; ++i) {
    State x = RandomState<D>(rng, pos, vel);
    switch (kind(rng)) {
      case 0:  // coincident position (cost 0), any velocity
        x.template head<2>() = target;
        break;
      case 1:  // at rest
        x.template tail<D>().setZero();
        break;
      case 2:  // coincident and at rest
        x.template head<2>() = target;
        x.template tail<D>().setZero();
        break;
      case 3:  // huge: the rescaled path
        x *= 1e60;
        break;
      case 4:  // non-finite: +inf
        x[i % (2 * D)] = i % 3 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                    : std::numeric_limits<double>::infinity();
        break;
      case 5:  // tiny
        x.template head<2>() = target + 1e-9 * x.template head<2>();
        break;
      default:
        break;
    }
    from.col(i) = x;
  }
  Eigen::VectorXd costs(columns);
  PffCostBatch<D>(from, target, r, w, costs);
  Eigen::VectorXd with_t(columns);
  std::vector<double> durations(columns, -1.0);
  PffCostBatch<D>(from, target, r, w, with_t, durations.data());
  for (int i = 0; i < columns; ++i) {
    const State x = from.col(i);
    double T = -1.0;
    const double scalar = PffCost<D, 2>(x, target, r, w, &T);
    // Bit for bit (== also holds for +inf; PffCost never returns NaN).
    ASSERT_EQ(std::memcmp(&costs[i], &scalar, sizeof scalar), 0)
        << "column " << i << " of " << columns << ": batch " << costs[i] << " scalar " << scalar
        << " from " << x.transpose() << " to " << target.transpose() << " w " << w;
    ASSERT_EQ(std::memcmp(&with_t[i], &scalar, sizeof scalar), 0) << "column " << i;
    ASSERT_EQ(std::memcmp(&durations[i], &T, sizeof T), 0)
        << "column " << i << ": batch T " << durations[i] << " scalar T " << T;
    // The arc from the batch's J and T is SolvePff's, bit for bit.
    const Arc<D> want = SolvePff<D, 2>(x, target, r, w);
    const Arc<D> got = SolvePffWithCost<D, 2>(x, target, r, w, with_t[i], durations[i]);
    ASSERT_EQ(std::memcmp(&want.cost, &got.cost, sizeof got.cost), 0) << i;
    if (!want.feasible()) continue;
    ASSERT_EQ(want.duration, got.duration) << i;
    ASSERT_EQ(want.to, got.to) << i;
    ASSERT_EQ(want.u0, got.u0) << i;
    ASSERT_EQ(want.u1, got.u1) << i;
  }
}

TEST(PffBatchTest, EqualsScalarBitForBit) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 400; ++trial) {
    const int columns = trial % 140;  // 0 .. 139: every tail, 1-3 chunks
    const double pos = std::pow(10.0, trial % 7 - 3);   // 1e-3 .. 1e3
    const double vel = std::pow(10.0, trial % 5 - 2);   // 1e-2 .. 1e2
    ExpectBatchEqualsScalar<2>(rng, columns, pos, vel, 0.1 + trial % 4);
    ExpectBatchEqualsScalar<3>(rng, columns, pos, vel, 1.0);
  }
  // No optimal arrival time: +inf except at the target itself.
  ExpectBatchEqualsScalar<2>(rng, 77, 5.0, 1.0, 0.0);
  ExpectBatchEqualsScalar<2>(rng, 77, 5.0, 1.0, -1.0);
}

// The planners' case in numbers: many pairs, each batch one target.
TEST(PffBatchTest, ManyPlannerLikePairsEqualScalar) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 2000; ++trial) ExpectBatchEqualsScalar<2>(rng, 32, 10.0, 2.0, 1.0);
}

}  // namespace
}  // namespace kinoplan::di
