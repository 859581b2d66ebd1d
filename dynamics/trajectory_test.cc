#include "dynamics/trajectory.h"

#include <cmath>

#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

ControlVector U(double a, double b) {
  ControlVector u(2);
  u << a, b;
  return u;
}

// A DI trajectory with a linear control on [0, 1] and a jump at t = 1.
Trajectory MakeDiTrajectory() {
  Trajectory traj;
  DoubleIntegrator2D::State x = DoubleIntegrator2D::State::Zero();
  const double dt = 0.1;
  for (int k = 0; k <= 10; ++k) {
    const double t = k * dt;
    traj.Append(t, x, U(1 - t, 2 * t));
    if (k < 10) {
      x = DoubleIntegrator2D::PropagateExact(x, U(1 - t, 2 * t), U(1 - t - dt, 2 * (t + dt)),
                                             dt);
    }
  }
  traj.Append(1.0, x, U(-1, 0));  // jump
  x = DoubleIntegrator2D::PropagateExact(x, U(-1, 0), U(-1, 0), 0.5);
  traj.Append(1.5, x, U(-1, 0));
  return traj;
}

TEST(TrajectoryTest, ResimulationReproducesExactFlow) {
  DoubleIntegrator2D di;
  const Trajectory traj = MakeDiTrajectory();
  ASSERT_TRUE(ValidateTrajectory(di, traj).ok()) << ValidateTrajectory(di, traj);
  const auto xs = Resimulate(di, traj, 0.01);
  ASSERT_EQ(xs.size(), traj.x.size());
  for (int i = 0; i < traj.size(); ++i) {
    EXPECT_LT((xs[i] - traj.x[i]).cwiseAbs().maxCoeff(), 1e-12) << i;
  }
}

TEST(TrajectoryTest, CostIsTheIntegralOfTheRate) {
  const Trajectory traj = MakeDiTrajectory();
  RunningCost cost{2.0, U(1.0, 3.0)};
  // Midpoint rule on a fine grid of the piecewise-linear control.
  double numeric = 0.0;
  const int n = 150000;  // the jump at t = 1 falls on a cell boundary
  const double T = traj.duration();
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * T / n;
    numeric += cost.Rate(ControlAt(traj, t)) * T / n;
  }
  EXPECT_NEAR(TrajectoryCost(cost, traj), numeric, 1e-8 * numeric);
  // Hand value: w*1.5 + int_0^1 (1-t)^2 + 3 (2t)^2 dt + 0.5 * 1
  //           = 3 + (1/3 + 4) + 0.5.
  EXPECT_NEAR(TrajectoryCost(cost, traj), 3.0 + 1.0 / 3.0 + 4.0 + 0.5, 1e-12);
}

TEST(TrajectoryTest, ConcatenateKeepsJumpsAndShiftsTime) {
  Trajectory a;
  a.Append(0, StateVector::Zero(4), U(1, 1));
  a.Append(1, StateVector::Ones(4), U(1, 1));
  Trajectory b;
  b.Append(0, StateVector::Ones(4), U(1, 1));  // continuous control
  b.Append(2, StateVector::Ones(4) * 2, U(0, 0));
  Trajectory c;
  c.Append(0, StateVector::Ones(4) * 2, U(5, 5));  // jump
  c.Append(1, StateVector::Ones(4) * 3, U(5, 5));
  a.Concatenate(b);
  ASSERT_EQ(a.size(), 3);
  EXPECT_EQ(a.t.back(), 3.0);
  a.Concatenate(c);
  ASSERT_EQ(a.size(), 5);
  EXPECT_EQ(a.t[2], 3.0);
  EXPECT_EQ(a.t[3], 3.0);
  EXPECT_EQ(a.u[3], U(5, 5));
  EXPECT_EQ(a.t[4], 4.0);
  DoubleIntegrator2D di;
  EXPECT_TRUE(ValidateTrajectory(di, a).ok());
}

TEST(TrajectoryTest, ValidateNamesTheBrokenRule) {
  DoubleIntegrator2D di;
  Trajectory t = MakeDiTrajectory();
  t.t[3] = t.t[2] - 0.01;
  EXPECT_NE(ValidateTrajectory(di, t).message().find("decreases"), std::string::npos);
  t = MakeDiTrajectory();
  t.x[4][0] = std::nan("");
  EXPECT_NE(ValidateTrajectory(di, t).message().find("not finite"), std::string::npos);
  t = MakeDiTrajectory();
  t.t[5] = t.t[4];
  EXPECT_NE(ValidateTrajectory(di, t).message().find("share t"), std::string::npos);
  KinematicCar car;
  t = MakeDiTrajectory();
  t.u[0] = ControlVector::Zero(3);
  EXPECT_FALSE(ValidateTrajectory(car, t).ok());
}

TEST(TrajectoryTest, ControlAtInterpolatesAndTakesTheLaterControlAtAJump) {
  const Trajectory traj = MakeDiTrajectory();
  EXPECT_NEAR(ControlAt(traj, 0.25)[1], 0.5, 1e-12);
  EXPECT_EQ(ControlAt(traj, 1.0), U(-1, 0));
  EXPECT_EQ(ControlAt(traj, 9.0), U(-1, 0));
}

}  // namespace
}  // namespace kinoplan
