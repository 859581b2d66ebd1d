// The kinematic car: state [x, y, theta, v], control [omega, a].
//
//   dx/dt = v cos(theta),  dy/dt = v sin(theta),  dtheta/dt = omega,  dv/dt = a.
//
//   KinematicCar car;   // default bounds |v| <= 2, |omega| <= 2, |a| <= 2
//   KinematicCar::State xdot = KinematicCar::F(x, u);
//
// Second derivatives (System::WeightedHessian), with weights mu:
//   H(th, th) = -v (mu_x cos th + mu_y sin th),
//   H(th, v) = H(v, th) = -mu_x sin th + mu_y cos th, every other entry 0.
// theta is unbounded along a trajectory; Canonicalize() wraps it to [-pi, pi).
//
// Rk4Hold(x, u, T, steps): `steps` RK4 steps of T / steps under the held
// control u, the arithmetic of Rk4StepFixed<KinematicCar>(y, u, u, T / steps)
// (dynamics/integrator.h) but for sin and cos (issue 11; deviation from
// calling libm at every stage: what, why, measured effect). Under a hold
// omega and a are constant, so the stage headings are theta + omega h / 2
// (stages 2 and 3 alike: k2 == k3 exactly) and theta + omega h: their cos
// and sin come from the step's start heading by angle addition, with the
// rotation by omega h / 2 (its cos and sin by Taylor polynomials when
// |omega h / 2| <= 0.02, libm's otherwise) and by omega h (its double
// angle), computed once per call; each step's end heading is rotated from
// its start, one rotation per step on the dependency chain. The form taking
// cos(theta) and sin(theta) also returns the end heading's (the learned
// steering carries them to the next hold instead of calling libm). Why: no
// sincos per step and at most one per call (sincos was 44 % of a float32
// controller rollout, and the rollout is one dependency chain: hold ->
// features -> network -> hold). Effect: the heading and speed are
// bit-identical to Rk4StepFixed's; positions agree to 1.8e-15 for holds of
// up to 0.15 s and 10 steps (the learned steering's calls) and to 3.3e-10
// for 15 s holds of 1500 steps, where the rotations' rounding drifts; the
// end cos and sin agree with libm's of the end heading to 3e-14 (short
// holds, headings up to 40 rad, where the heading's own rounding dominates)
// and 4.9e-12 (15 s) (system_test).
#ifndef KINOPLAN_DYNAMICS_KINEMATIC_CAR_H_
#define KINOPLAN_DYNAMICS_KINEMATIC_CAR_H_

#include <cmath>

#include <Eigen/Core>

#include "dynamics/system.h"

namespace kinoplan {

// Wraps an angle to [-pi, pi).
double WrapAngle(double angle);

class KinematicCar final : public System {
 public:
  static constexpr int kStateDim = 4;
  static constexpr int kControlDim = 2;
  enum : int { kX = 0, kY = 1, kTheta = 2, kV = 3 };
  enum : int { kOmega = 0, kAccel = 1 };
  using State = Eigen::Matrix<double, 4, 1>;
  using Control = Eigen::Matrix<double, 2, 1>;

  // |v| <= 2, |omega| <= 2, |a| <= 2: the ranges of the paper's data set.
  static Bounds DefaultBounds();

  explicit KinematicCar(Bounds bounds = DefaultBounds());

  static State F(const State& x, const Control& u) {
    State xdot;
    xdot << x[kV] * std::cos(x[kTheta]), x[kV] * std::sin(x[kTheta]), u[kOmega], u[kAccel];
    return xdot;
  }

  // See above; steps >= 1.
  static State Rk4Hold(const State& x, const Control& u, double T, int steps) {
    return Rk4Hold(x, std::cos(x[kTheta]), std::sin(x[kTheta]), u, T, steps);
  }
  // The same, bit for bit, with cos_theta = std::cos(x[kTheta]) and
  // sin_theta = std::sin(x[kTheta]) given (a caller that needs them too, or
  // integrates several holds from one state, computes them once). cos_end
  // and sin_end (optional) get the rotated cos and sin of the end heading
  // (within 1e-15 of libm's for a hold of the learned steering; see above).
  static State Rk4Hold(const State& x, double cos_theta, double sin_theta, const Control& u,
                       double T, int steps, double* cos_end = nullptr,
                       double* sin_end = nullptr);

 private:
  void DoDerivative(const StateVector& x, const ControlVector& u,
                    StateVector* xdot) const override;
  void DoJacobians(const StateVector& x, const ControlVector& u, StateJacobian* A,
                   ControlJacobian* B) const override;
  void DoCanonicalize(StateVector* x) const override;
  bool DoHasSecondDerivatives() const override { return true; }
  void DoWeightedHessian(const StateVector& x, const ControlVector& u, const StateVector& mu,
                         PointHessian* H) const override;
};

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_KINEMATIC_CAR_H_
