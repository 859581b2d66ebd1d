#include "steering/double_integrator_steering.h"

#include <cmath>
#include <limits>
#include <random>

#include "dynamics/double_integrator.h"
#include "dynamics/running_cost.h"
#include "dynamics/trajectory.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

template <class T>
class DiSteeringTest : public ::testing::Test {};
template <int N>
struct Dim {
  static constexpr int D = N;
};
using Dims = ::testing::Types<Dim<2>, Dim<3>>;
TYPED_TEST_SUITE(DiSteeringTest, Dims);

StateVector RandomStateVector(std::mt19937_64& rng, int d, double pos, double vel) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StateVector x(2 * d);
  for (int i = 0; i < d; ++i) x[i] = pos * u(rng);
  for (int i = 0; i < d; ++i) x[d + i] = vel * u(rng);
  return x;
}

template <int D>
RunningCost MakeCost(double w, double r0) {
  RunningCost cost;
  cost.time_weight = w;
  cost.control_weight = ControlVector::Ones(D);
  cost.control_weight[0] = r0;
  return cost;
}

double MaxAbs(const StateVector& x) { return x.cwiseAbs().maxCoeff(); }

// The contract every edge must meet (steering.h, dynamics/trajectory.h).
void ExpectEdgeContract(const System& system, const RunningCost& cost, const StateVector& from,
                        const Edge& edge, double sample_dt) {
  const Trajectory& traj = edge.trajectory;
  ASSERT_TRUE(ValidateTrajectory(system, traj).ok()) << ValidateTrajectory(system, traj);
  EXPECT_EQ(traj.t.front(), 0.0);
  EXPECT_EQ(traj.t.back(), edge.duration);
  EXPECT_EQ(traj.x.front(), from);
  EXPECT_EQ(traj.x.back(), edge.end_state);
  for (int i = 0; i + 1 < traj.size(); ++i) {
    EXPECT_GT(traj.t[i + 1], traj.t[i]);
    EXPECT_LE(traj.t[i + 1] - traj.t[i], sample_dt * (1 + 1e-12));
  }
  // Cost: the integral under the first-order-hold convention.
  EXPECT_NEAR(TrajectoryCost(cost, traj), edge.cost, 1e-9 * edge.cost);
  // Dynamics: re-simulating the samples' own controls (RK4) gives the samples.
  const std::vector<StateVector> xs = Resimulate(system, traj, 0.01);
  const double scale = std::max(MaxAbs(from), MaxAbs(edge.end_state));
  for (int i = 0; i < traj.size(); ++i) {
    EXPECT_LT((xs[i] - traj.x[i]).cwiseAbs().maxCoeff(), 1e-9 * scale) << i;
  }
}

TYPED_TEST(DiSteeringTest, PartialEdgesMeetTheContract) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  const RunningCost cost = MakeCost<D>(0.7, 2.5);
  DoubleIntegratorSteeringOptions options;
  options.sample_dt = 0.1;
  DoubleIntegratorSteering<D> concrete(di, cost, options);
  Steering& steer = concrete;
  EXPECT_TRUE(steer.partial_is_exact());
  EXPECT_TRUE(steer.supports_full());
  EXPECT_EQ(&steer.system(), &di);
  std::mt19937_64 rng(1);
  Edge edge;  // reused: the buffers keep their capacity
  for (int trial = 0; trial < 100; ++trial) {
    const StateVector from = RandomStateVector(rng, D, 5.0, 2.0);
    const Eigen::Vector2d to = RandomStateVector(rng, D, 5.0, 0.0).head<2>();
    double T = 0;
    const double J = steer.SegCostPartial(from, to, &T);
    ASSERT_TRUE(steer.SteerPartial(from, to, &edge));
    EXPECT_EQ(edge.cost, J);
    EXPECT_EQ(edge.duration, T);
    EXPECT_EQ(edge.end_error, 0.0);
    EXPECT_EQ(di.Position(edge.end_state), to);  // exactly
    ExpectEdgeContract(di, cost, from, edge, options.sample_dt);
    // The end control is zero (free final velocity: transversality).
    EXPECT_EQ(edge.trajectory.u.back().cwiseAbs().maxCoeff(), 0.0);
  }
}

TYPED_TEST(DiSteeringTest, FullEdgesMeetTheContract) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  const RunningCost cost = MakeCost<D>(2.0, 0.3);
  DoubleIntegratorSteering<D> concrete(di, cost);
  Steering& steer = concrete;
  std::mt19937_64 rng(2);
  Edge edge;
  for (int trial = 0; trial < 100; ++trial) {
    const StateVector from = RandomStateVector(rng, D, 5.0, 2.0);
    const StateVector to = RandomStateVector(rng, D, 5.0, 2.0);
    double T = 0;
    const double J = steer.SegCostFull(from, to, &T);
    ASSERT_TRUE(steer.SteerFull(from, to, &edge));
    EXPECT_EQ(edge.cost, J);
    EXPECT_EQ(edge.duration, T);
    EXPECT_EQ(edge.end_state, to);
    ExpectEdgeContract(di, cost, from, edge, concrete.options().sample_dt);
  }
}

TYPED_TEST(DiSteeringTest, PartialEndStateRoundTripsThroughFull) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  DoubleIntegratorSteering<D> steer(di, MakeCost<D>(1.0, 1.0));
  std::mt19937_64 rng(3);
  Edge partial, full;
  for (int trial = 0; trial < 100; ++trial) {
    const StateVector from = RandomStateVector(rng, D, 5.0, 2.0);
    const Eigen::Vector2d to = RandomStateVector(rng, D, 5.0, 0.0).head<2>();
    ASSERT_TRUE(steer.SteerPartial(from, to, &partial));
    ASSERT_TRUE(steer.SteerFull(from, partial.end_state, &full));
    EXPECT_NEAR(full.cost, partial.cost, 1e-9 * partial.cost);
    ASSERT_EQ(full.trajectory.size(), partial.trajectory.size());
    for (int i = 0; i < full.trajectory.size(); ++i) {
      EXPECT_LT((full.trajectory.x[i] - partial.trajectory.x[i]).cwiseAbs().maxCoeff(),
                1e-9 * (1 + MaxAbs(from)));
    }
  }
}

TYPED_TEST(DiSteeringTest, BatchEqualsOneByOne) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  DoubleIntegratorSteering<D> steer(di, MakeCost<D>(1.5, 0.5));
  std::mt19937_64 rng(4);
  Eigen::MatrixXd from(2 * D, 64);
  for (int i = 0; i < from.cols(); ++i) from.col(i) = RandomStateVector(rng, D, 5.0, 2.0);
  const Eigen::Vector2d to(1.0, -2.0);
  Eigen::VectorXd costs(from.cols());
  steer.SegCostPartialBatch(from, to, costs);
  for (int i = 0; i < from.cols(); ++i) {
    EXPECT_EQ(costs[i], steer.SegCostPartial(StateVector(from.col(i)), to));
  }
}

// SteerPartial after a batch (which then reuses the batch's J and T) gives
// the edge a fresh steering solves, bit for bit, for the batch's states and
// target, and for states and targets not in it.
TYPED_TEST(DiSteeringTest, SteerAfterABatchEqualsAFreshSolve) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  DoubleIntegratorSteering<D> batched(di, MakeCost<D>(1.5, 0.5));
  DoubleIntegratorSteering<D> fresh(di, MakeCost<D>(1.5, 0.5));
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd from(2 * D, 1 + trial % 40);
    for (int i = 0; i < from.cols(); ++i) from.col(i) = RandomStateVector(rng, D, 5.0, 2.0);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    const Eigen::Vector2d to(u(rng), u(rng));
    Eigen::VectorXd costs(from.cols());
    batched.SegCostPartialBatch(from, to, costs);
    for (int i = 0; i <= from.cols(); ++i) {
      // Column i, then (i == cols) a state of no batch; the batch's target,
      // and for even i another one.
      const StateVector x =
          i < from.cols() ? StateVector(from.col(i)) : RandomStateVector(rng, D, 5.0, 2.0);
      const Eigen::Vector2d target = i % 2 == 0 ? to : Eigen::Vector2d(to + Eigen::Vector2d(1, 1));
      Edge a, b;
      ASSERT_EQ(batched.SteerPartial(x, target, &a), fresh.SteerPartial(x, target, &b));
      ASSERT_EQ(a.cost, b.cost) << trial << " " << i;
      ASSERT_EQ(a.duration, b.duration);
      ASSERT_EQ(a.end_state, b.end_state);
      ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
      for (int k = 0; k < a.trajectory.size(); ++k) {
        ASSERT_EQ(a.trajectory.t[k], b.trajectory.t[k]);
        ASSERT_EQ(a.trajectory.x[k], b.trajectory.x[k]);
        ASSERT_EQ(a.trajectory.u[k], b.trajectory.u[k]);
      }
      if (i < from.cols() && i % 2 == 0) ASSERT_EQ(a.cost, costs[i]);
    }
  }
}

TYPED_TEST(DiSteeringTest, AlreadyThereIsAOneSampleEdge) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  const RunningCost cost = MakeCost<D>(1.0, 1.0);
  DoubleIntegratorSteering<D> steer(di, cost);
  std::mt19937_64 rng(5);
  const StateVector from = RandomStateVector(rng, D, 5.0, 2.0);
  Edge edge;
  double T = -1;
  EXPECT_EQ(steer.SegCostFull(from, from, &T), 0.0);
  EXPECT_EQ(T, 0.0);
  ASSERT_TRUE(steer.SteerFull(from, from, &edge));
  EXPECT_EQ(edge.cost, 0.0);
  EXPECT_EQ(edge.trajectory.size(), 1);
  EXPECT_EQ(edge.end_state, from);
  EXPECT_TRUE(ValidateTrajectory(di, edge.trajectory).ok());
  const Eigen::Vector2d here = di.Position(from);
  EXPECT_EQ(steer.SegCostPartial(from, here, &T), 0.0);
  ASSERT_TRUE(steer.SteerPartial(from, here, &edge));
  EXPECT_EQ(edge.cost, 0.0);
  EXPECT_EQ(edge.duration, 0.0);
  EXPECT_EQ(edge.end_state, from);
}

TYPED_TEST(DiSteeringTest, NoTimeCostIsInfeasible) {
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  DoubleIntegratorSteering<D> steer(di, MakeCost<D>(0.0, 1.0));
  std::mt19937_64 rng(6);
  const StateVector from = RandomStateVector(rng, D, 5.0, 2.0);
  const StateVector to = RandomStateVector(rng, D, 5.0, 2.0);
  Edge edge;
  EXPECT_EQ(steer.SegCostFull(from, to), Steering::kInfeasible);
  EXPECT_FALSE(steer.SteerFull(from, to, &edge));
  EXPECT_EQ(steer.SegCostPartial(from, to.head<2>()), Steering::kInfeasible);
  EXPECT_FALSE(steer.SteerPartial(from, to.head<2>(), &edge));
}

TYPED_TEST(DiSteeringTest, AbsurdlyLongEdgesAreRefused) {
  // Rest to rest over 1e12: T = sqrt(6e12) ~ 2.4e6 s, more than
  // kMaxEdgeSamples samples at 0.05 s. SegCost still answers.
  constexpr int D = TypeParam::D;
  DoubleIntegrator<D> di;
  DoubleIntegratorSteering<D> steer(di, MakeCost<D>(1.0, 1.0));
  const StateVector from = StateVector::Zero(2 * D);
  StateVector to = from;
  to[0] = 1e12;
  double T = 0;
  EXPECT_NEAR(steer.SegCostFull(from, to, &T), 8e6 / std::sqrt(6.0), 1e-3);
  EXPECT_NEAR(T, std::sqrt(6e12), 1e-6);
  Edge edge;
  EXPECT_FALSE(steer.SteerFull(from, to, &edge));
  EXPECT_FALSE(steer.SteerPartial(from, to.head<2>(), &edge));
  to[0] = 1e4;  // T ~ 245 s: 4899 samples
  EXPECT_TRUE(steer.SteerFull(from, to, &edge));
  EXPECT_EQ(edge.trajectory.size(), 4900);
}

TEST(DiSteeringOptionsTest, BadInputIsAStatus) {
  DoubleIntegrator2D di;
  RunningCost cost{1.0, ControlVector::Ones(2)};
  EXPECT_TRUE(DoubleIntegrator2DSteering::Create(di, cost).ok());
  DoubleIntegratorSteeringOptions options;
  options.sample_dt = 0.0;
  auto bad = DoubleIntegrator2DSteering::Create(di, cost, options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("sample_dt"), std::string::npos);
  options.sample_dt = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(options.Validate().ok());
  RunningCost wrong{1.0, ControlVector::Ones(3)};
  EXPECT_FALSE(DoubleIntegrator2DSteering::Create(di, wrong).ok());
  RunningCost negative{1.0, ControlVector::Ones(2)};
  negative.control_weight[1] = -1.0;
  EXPECT_FALSE(DoubleIntegrator2DSteering::Create(di, negative).ok());
}

TEST(DiSteeringTest3D, PartialFixesOnlyTheWorkspaceAxes) {
  DoubleIntegrator<3> di;
  DoubleIntegratorSteering<3> steer(di, MakeCost<3>(1.0, 1.0));
  StateVector from = StateVector::Zero(6);
  from[2] = 1.0;  // z
  from[5] = 0.5;  // vz
  Edge edge;
  ASSERT_TRUE(steer.SteerPartial(from, Eigen::Vector2d(2.0, 0.0), &edge));
  // z coasts (its position is free: no control spent on it).
  EXPECT_NEAR(edge.end_state[2], 1.0 + 0.5 * edge.duration, 1e-12);
  EXPECT_EQ(edge.end_state[5], 0.5);
  // The same cost as the 2-D problem.
  DoubleIntegrator2D di2;
  DoubleIntegrator2DSteering steer2(di2, MakeCost<2>(1.0, 1.0));
  EXPECT_DOUBLE_EQ(edge.cost, steer2.SegCostPartial(StateVector::Zero(4), {2.0, 0.0}));
}

}  // namespace
}  // namespace kinoplan
