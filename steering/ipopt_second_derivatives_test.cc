#include "steering/ipopt_second_derivatives.h"

#include <memory>
#include <random>

#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

// d/dz (mu' J(z)) by central differences of the analytic Jacobians, z = (x, u).
PointHessian FiniteDifferenceHessian(const System& sys, const StateVector& x,
                                     const ControlVector& u, const StateVector& mu) {
  const int n = sys.state_dim(), m = sys.control_dim();
  PointHessian H(n + m, n + m);
  const double h = 1e-6;
  auto row = [&](const StateVector& xx, const ControlVector& uu) {
    StateJacobian A;
    ControlJacobian B;
    sys.Jacobians(xx, uu, &A, &B);
    Eigen::VectorXd g(n + m);
    g.head(n) = A.transpose() * mu;
    g.tail(m) = B.transpose() * mu;
    return g;
  };
  for (int j = 0; j < n + m; ++j) {
    StateVector xp = x, xm = x;
    ControlVector up = u, um = u;
    if (j < n) {
      xp[j] += h;
      xm[j] -= h;
    } else {
      up[j - n] += h;
      um[j - n] -= h;
    }
    H.col(j) = (row(xp, up) - row(xm, um)) / (2 * h);
  }
  return H;
}

TEST(SecondDerivativesTest, MatchFiniteDifferencesOfJacobians) {
  std::vector<std::unique_ptr<System>> systems;
  systems.push_back(std::make_unique<KinematicCar>());
  systems.push_back(std::make_unique<DoubleIntegrator2D>());
  systems.push_back(std::make_unique<DoubleIntegrator<3>>());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-3, 3);
  for (const auto& sys : systems) {
    auto d2f = MakeSecondDerivatives(*sys);
    ASSERT_NE(d2f, nullptr) << sys->name();
    for (int trial = 0; trial < 50; ++trial) {
      StateVector x(sys->state_dim()), mu(sys->state_dim());
      ControlVector u(sys->control_dim());
      for (int i = 0; i < x.size(); ++i) x[i] = d(rng), mu[i] = d(rng);
      for (int i = 0; i < u.size(); ++i) u[i] = d(rng);
      PointHessian H;
      d2f->WeightedHessian(x, u, mu, &H);
      const PointHessian fd = FiniteDifferenceHessian(*sys, x, u, mu);
      ASSERT_EQ(H.rows(), fd.rows());
      EXPECT_LT((H - fd).cwiseAbs().maxCoeff(), 1e-7) << sys->name() << "\n" << H << "\n" << fd;
      EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(SecondDerivativesTest, CarHessianIsNotTriviallyZero) {
  KinematicCar car;
  auto d2f = MakeSecondDerivatives(car);
  StateVector x(4), mu(4);
  x << 0, 0, 0.3, 1.5;
  mu << 1, 2, 0, 0;
  ControlVector u = ControlVector::Zero(2);
  PointHessian H;
  d2f->WeightedHessian(x, u, mu, &H);
  EXPECT_GT(H.cwiseAbs().maxCoeff(), 0.5);
}

}  // namespace
}  // namespace kinoplan
