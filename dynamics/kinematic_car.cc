#include "dynamics/kinematic_car.h"

#include <cmath>

namespace kinoplan {

double WrapAngle(double angle) {
  double a = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

Bounds KinematicCar::DefaultBounds() {
  Bounds b = Bounds::Unbounded(kStateDim, kControlDim);
  b.state_lower[kV] = -2.0;
  b.state_upper[kV] = 2.0;
  b.control_lower.setConstant(-2.0);
  b.control_upper.setConstant(2.0);
  return b;
}

KinematicCar::KinematicCar(Bounds bounds)
    : System("kinematic_car", kStateDim, kControlDim, {kX, kY}, std::move(bounds)) {}

void KinematicCar::DoDerivative(const StateVector& x, const ControlVector& u,
                                StateVector* xdot) const {
  *xdot = F(x, u);
}

void KinematicCar::DoJacobians(const StateVector& x, const ControlVector&,
                               StateJacobian* A, ControlJacobian* B) const {
  const double c = std::cos(x[kTheta]), s = std::sin(x[kTheta]);
  (*A)(kX, kTheta) = -x[kV] * s;
  (*A)(kX, kV) = c;
  (*A)(kY, kTheta) = x[kV] * c;
  (*A)(kY, kV) = s;
  (*B)(kTheta, kOmega) = 1.0;
  (*B)(kV, kAccel) = 1.0;
}

void KinematicCar::DoWeightedHessian(const StateVector& x, const ControlVector&,
                                     const StateVector& mu, PointHessian* H) const {
  const double c = std::cos(x[kTheta]), s = std::sin(x[kTheta]);
  (*H)(kTheta, kTheta) = -x[kV] * (mu[kX] * c + mu[kY] * s);
  (*H)(kTheta, kV) = (*H)(kV, kTheta) = -mu[kX] * s + mu[kY] * c;
}

void KinematicCar::DoCanonicalize(StateVector* x) const {
  (*x)[kTheta] = WrapAngle((*x)[kTheta]);
}

}  // namespace kinoplan
