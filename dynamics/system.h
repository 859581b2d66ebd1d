// A continuous-time control system dx/dt = f(x, u).
//
//   KinematicCar car;                       // any System
//   StateVector x(4);  x << 0, 0, 0.3, 1;
//   ControlVector u(2); u << 0.5, -1;
//   StateVector xdot = car.Derivative(x, u);
//   StateJacobian A; ControlJacobian B;
//   car.Jacobians(x, u, &A, &B);            // A = df/dx, B = df/du
//   Eigen::Vector2d p = car.Position(x);    // the partial state
//   if (car.has_second_derivatives()) {     // optional capability
//     PointHessian H;
//     car.WeightedHessian(x, u, mu, &H);    // sum_i mu_i d2 f_i / d(x, u)2
//   }
//
// The *partial state* is the part of the state the planners sample and the
// PFF steering fixes at the end of an edge: the position in the 2-D
// workspace (scenario files are 2-D). The rest (velocity, heading) is free.
//
// Public methods are non-virtual and check dimensions (always on: a mismatch
// is a bug), then call the private virtual Do* of the model (Drake's NVI).
// Bounds: a component without a bound has -inf / +inf.
#ifndef KINOPLAN_DYNAMICS_SYSTEM_H_
#define KINOPLAN_DYNAMICS_SYSTEM_H_

#include <array>
#include <string>

#include <Eigen/Core>

#include "base/check.h"
#include "dynamics/types.h"

namespace kinoplan {

struct Bounds {
  StateVector state_lower, state_upper;
  ControlVector control_lower, control_upper;

  // Unbounded (±inf) bounds of the given dimensions.
  static Bounds Unbounded(int state_dim, int control_dim);
};

class System {
 public:
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  // A stable identifier, as in scenario files: "double_integrator_2d", "kinematic_car".
  const std::string& name() const { return name_; }
  int state_dim() const { return state_dim_; }
  int control_dim() const { return control_dim_; }

  // Indices in the state of the partial state (the 2-D position).
  const std::array<int, 2>& position_indices() const { return position_indices_; }
  Eigen::Vector2d Position(const StateVector& x) const {
    KINOPLAN_CHECK(x.size() == state_dim_) << x.size() << " vs " << state_dim_;
    return {x[position_indices_[0]], x[position_indices_[1]]};
  }

  const Bounds& bounds() const { return bounds_; }

  // f(x, u).
  StateVector Derivative(const StateVector& x, const ControlVector& u) const {
    CheckDims(x, u);
    StateVector xdot(state_dim_);
    DoDerivative(x, u, &xdot);
    return xdot;
  }

  // A = df/dx (n x n), B = df/du (n x m), analytic.
  void Jacobians(const StateVector& x, const ControlVector& u, StateJacobian* A,
                 ControlJacobian* B) const {
    CheckDims(x, u);
    KINOPLAN_CHECK(A != nullptr && B != nullptr);
    A->setZero(state_dim_, state_dim_);
    B->setZero(state_dim_, control_dim_);
    DoJacobians(x, u, A, B);
  }

  // Optional capability: the second derivatives of f, for optimisers that
  // use an exact Hessian (the Ipopt collocation). A model that provides them
  // overrides DoHasSecondDerivatives (true) and DoWeightedHessian; its tests
  // check them against central differences of Jacobians.
  bool has_second_derivatives() const { return DoHasSecondDerivatives(); }
  // H(x, u; mu) = sum_i mu_i d^2 f_i / d(x, u)^2 over the stacked (x, u):
  // symmetric, (n + m) x (n + m), resized and overwritten. Only when
  // has_second_derivatives() (checked).
  void WeightedHessian(const StateVector& x, const ControlVector& u, const StateVector& mu,
                       PointHessian* H) const {
    CheckDims(x, u);
    KINOPLAN_CHECK(mu.size() == state_dim_ && H != nullptr);
    KINOPLAN_CHECK(has_second_derivatives()) << name_ << " has no second derivatives";
    H->setZero(state_dim_ + control_dim_, state_dim_ + control_dim_);
    DoWeightedHessian(x, u, mu, H);
  }

  // The same state in canonical form (e.g. headings wrapped to [-pi, pi)).
  // Identity for systems without angles.
  StateVector Canonicalize(const StateVector& x) const {
    KINOPLAN_CHECK(x.size() == state_dim_);
    StateVector y = x;
    DoCanonicalize(&y);
    return y;
  }

  // True when every component is within its bounds (and finite).
  bool StateWithinBounds(const StateVector& x, double tolerance = 0.0) const;
  bool ControlWithinBounds(const ControlVector& u, double tolerance = 0.0) const;
  // The control clamped into its bounds.
  ControlVector ClampControl(const ControlVector& u) const;

 protected:
  System(std::string name, int state_dim, int control_dim,
         std::array<int, 2> position_indices, Bounds bounds);

 private:
  void CheckDims(const StateVector& x, const ControlVector& u) const {
    KINOPLAN_CHECK(x.size() == state_dim_) << x.size() << " vs " << state_dim_;
    KINOPLAN_CHECK(u.size() == control_dim_) << u.size() << " vs " << control_dim_;
  }

  virtual void DoDerivative(const StateVector& x, const ControlVector& u,
                            StateVector* xdot) const = 0;
  // A and B come zeroed and sized; set the non-zeros.
  virtual void DoJacobians(const StateVector& x, const ControlVector& u,
                           StateJacobian* A, ControlJacobian* B) const = 0;
  virtual void DoCanonicalize(StateVector* /*x*/) const {}
  virtual bool DoHasSecondDerivatives() const { return false; }
  // H comes zeroed and sized; add the non-zeros.
  virtual void DoWeightedHessian(const StateVector& /*x*/, const ControlVector& /*u*/,
                                 const StateVector& /*mu*/, PointHessian* /*H*/) const {}

  std::string name_;
  int state_dim_;
  int control_dim_;
  std::array<int, 2> position_indices_;
  Bounds bounds_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_SYSTEM_H_
