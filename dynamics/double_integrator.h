// The d-dimensional double integrator: state [p (d); v (d)], control a (d).
//
//   dp/dt = v,  dv/dt = u.
//
//   DoubleIntegrator2D di;                       // unbounded
//   DoubleIntegrator2D::State x = ..., y;
//   y = DoubleIntegrator2D::PropagateExact(x, u0, u1, h);   // u linear in t
//
// The system is linear (A = [0 I; 0 0], B = [0; I]); for a control that is
// linear in time on [0, h], u(t) = u0 + (u1 - u0) t / h, the flow is exact:
//   v(h) = v0 + h (u0 + u1) / 2
//   p(h) = p0 + h v0 + h^2 (2 u0 + u1) / 6.
// f is linear: its second derivatives (System::WeightedHessian) are zero.
// Bounds: velocity components in [vlo, vhi] when given, controls likewise.
#ifndef KINOPLAN_DYNAMICS_DOUBLE_INTEGRATOR_H_
#define KINOPLAN_DYNAMICS_DOUBLE_INTEGRATOR_H_

#include <string>
#include <utility>

#include <Eigen/Core>

#include "dynamics/system.h"

namespace kinoplan {

template <int D>
class DoubleIntegrator final : public System {
 public:
  // The partial state is (p_0, p_1): the workspace is the first two axes.
  static_assert(D >= 2 && 2 * D <= kMaxStateDim, "dimension");
  static constexpr int kDim = D;
  static constexpr int kStateDim = 2 * D;
  static constexpr int kControlDim = D;
  using State = Eigen::Matrix<double, 2 * D, 1>;
  using Control = Eigen::Matrix<double, D, 1>;

  explicit DoubleIntegrator(Bounds bounds = Bounds::Unbounded(2 * D, D))
      : System(Name(), 2 * D, D, {0, 1}, std::move(bounds)) {}

  static std::string Name() {
    return "double_integrator_" + std::to_string(D) + "d";
  }

  // f(x, u) = [v; u].
  static State F(const State& x, const Control& u) {
    State xdot;
    xdot.template head<D>() = x.template tail<D>();
    xdot.template tail<D>() = u;
    return xdot;
  }

  // Exact flow over [0, h] for u linear from u0 to u1 (constant if equal).
  static State PropagateExact(const State& x, const Control& u0, const Control& u1,
                              double h) {
    State y;
    y.template head<D>() = x.template head<D>() + h * x.template tail<D>() +
                           (h * h / 6.0) * (2.0 * u0 + u1);
    y.template tail<D>() = x.template tail<D>() + (0.5 * h) * (u0 + u1);
    return y;
  }

 private:
  void DoDerivative(const StateVector& x, const ControlVector& u,
                    StateVector* xdot) const override {
    *xdot = F(x, u);
  }
  void DoJacobians(const StateVector&, const ControlVector&, StateJacobian* A,
                   ControlJacobian* B) const override {
    A->template block<D, D>(0, D).setIdentity();
    B->template block<D, D>(D, 0).setIdentity();
  }
  bool DoHasSecondDerivatives() const override { return true; }  // H = 0
};

using DoubleIntegrator2D = DoubleIntegrator<2>;

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_DOUBLE_INTEGRATOR_H_
