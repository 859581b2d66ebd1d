#include "steering/ipopt_steering.h"

#include <cmath>

#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "dynamics/trajectory.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

TEST(IpoptSteeringTest, CarPartialEdgeMeetsTheContract) {
  KinematicCar car;
  const RunningCost cost{1.0, ControlVector::Ones(2)};
  auto steer = IpoptSteering::Create(car, cost);
  ASSERT_TRUE(steer.ok()) << steer.status();
  EXPECT_FALSE((*steer)->partial_is_exact());
  EXPECT_FALSE((*steer)->supports_full());
  StateVector from(4);
  from << -1.0, 2.5, 0.4, 0.5;
  const Eigen::Vector2d to(1.0, -0.5);
  double T = 0;
  const double J = (*steer)->SegCostPartial(from, to, &T);
  ASSERT_TRUE(std::isfinite(J));
  Edge edge;
  ASSERT_TRUE((*steer)->SteerPartial(from, to, &edge));
  EXPECT_EQ(edge.cost, J);
  EXPECT_EQ(edge.duration, T);
  EXPECT_EQ(edge.trajectory.x.front(), from);
  EXPECT_EQ(edge.trajectory.t.front(), 0.0);
  EXPECT_DOUBLE_EQ(edge.trajectory.t.back(), T);
  EXPECT_EQ(edge.end_state, edge.trajectory.x.back());
  EXPECT_LT(edge.end_error, 1e-4);
  EXPECT_NEAR(edge.cost, TrajectoryCost(cost, edge.trajectory), 1e-12);
  EXPECT_TRUE(ValidateTrajectory(car, edge.trajectory).ok());
  // A different target is solved anew.
  EXPECT_NE((*steer)->SegCostPartial(from, Eigen::Vector2d(3, 3)), J);
}

TEST(IpoptSteeringTest, UnreachableIsInfinite) {
  KinematicCar car;
  IpoptCollocationOptions o;
  o.tf_max = 0.5;
  o.random_guesses = 0;
  auto steer = IpoptSteering::Create(car, RunningCost{1.0, ControlVector::Ones(2)}, o);
  ASSERT_TRUE(steer.ok());
  StateVector from = StateVector::Zero(4);
  EXPECT_EQ((*steer)->SegCostPartial(from, Eigen::Vector2d(5, 0)), Steering::kInfeasible);
  Edge edge;
  EXPECT_FALSE((*steer)->SteerPartial(from, Eigen::Vector2d(5, 0), &edge));
  ASSERT_TRUE((*steer)->last_result().has_value());
  EXPECT_FALSE((*steer)->last_result()->ok());
}

TEST(IpoptSteeringTest, DoubleIntegratorFromRestMatchesClosedForm) {
  // From rest, position fixed, velocity free: T* = sqrt(3 d), J* = 4 T* / 3.
  DoubleIntegrator2D di;
  auto steer = IpoptSteering::Create(di, RunningCost{1.0, ControlVector::Ones(2)});
  ASSERT_TRUE(steer.ok());
  StateVector from = StateVector::Zero(4);
  double T;
  const double J = (*steer)->SegCostPartial(from, Eigen::Vector2d(1.2, 1.6), &T);  // d = 2
  EXPECT_NEAR(T, std::sqrt(6.0), 1e-6);
  EXPECT_NEAR(J, 4 * std::sqrt(6.0) / 3, 1e-6);
}

}  // namespace
}  // namespace kinoplan
