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

KinematicCar::State KinematicCar::Rk4Hold(const State& x, double cos_theta,
                                          double sin_theta, const Control& u, double T,
                                          int steps, double* cos_end, double* sin_end) {
  const double h = T / steps;
  const double w = u[kOmega], a = u[kAccel];
  // Rk4StepFixed's heading and speed increments: (h / 6) (k1 + 2 (k2 + k3) + k4).
  const double dtheta = (h / 6.0) * ((w + 2.0 * (w + w)) + w);
  const double dv = (h / 6.0) * ((a + 2.0 * (a + a)) + a);
  // cos and sin of the half-step rotation. For the learned steering's
  // steps (h <= 0.01 s, |w| <= 2: |half| <= 0.01) their Taylor polynomials,
  // truncated where the next term is below 1e-20 for |half| <= 0.02, are
  // libm's values to a few 1e-17 at a fraction of the latency of a sincos
  // call, which is on the rollout's critical path (system_test's bounds
  // against Rk4StepFixed hold unchanged).
  const double half = 0.5 * h * w;
  double ch, sh;
  if (std::abs(half) <= 0.02) {
    const double z = half * half;
    ch = 1.0 + z * (-1.0 / 2.0 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0))));
    sh = half + half * z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0)));
  } else {
    ch = std::cos(half);
    sh = std::sin(half);
  }
  // The rotation by w h (double angle): each step's end heading from its
  // start, so that one rotation per step is on the dependency chain.
  const double c2 = 1.0 - 2.0 * (sh * sh), s2 = 2.0 * (sh * ch);
  double px = x[kX], py = x[kY], theta = x[kTheta], v = x[kV];
  double c = cos_theta, s = sin_theta;
  for (int k = 0; k < steps; ++k) {
    const double cm = c * ch - s * sh, sm = s * ch + c * sh;  // heading + w h / 2
    const double ce = c * c2 - s * s2, se = s * c2 + c * s2;  // heading + w h
    const double vm = v + (0.5 * h) * a, ve = v + h * a;       // stage speeds
    const double k1x = v * c, k1y = v * s, kmx = vm * cm, kmy = vm * sm;
    px = px + (h / 6.0) * ((k1x + 2.0 * (kmx + kmx)) + ve * ce);
    py = py + (h / 6.0) * ((k1y + 2.0 * (kmy + kmy)) + ve * se);
    theta = theta + dtheta;
    v = v + dv;
    c = ce;
    s = se;
  }
  if (cos_end != nullptr) *cos_end = c;
  if (sin_end != nullptr) *sin_end = s;
  State y;
  y << px, py, theta, v;
  return y;
}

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
