// Second derivatives of the dynamics, as the exact Hessian of a collocation
// Lagrangian needs them: for a weight vector mu (n),
//
//   H(x, u; mu) = sum_i mu_i * d^2 f_i / d(x, u)^2      ((n + m) x (n + m), symmetric)
//
//   std::unique_ptr<DynamicsSecondDerivatives> d2f = MakeSecondDerivatives(car);
//   if (d2f) d2f->WeightedHessian(x, u, mu, &H);   // nullptr: model unknown here
//
// Known models: DoubleIntegrator<D> (f is linear: H = 0) and KinematicCar,
//   f = (v cos th, v sin th, omega, a):
//   H(th, th) = -v (mu_x cos th + mu_y sin th),
//   H(th, v) = H(v, th) = -mu_x sin th + mu_y cos th, every other entry 0.
// Kept beside the Ipopt steering (not in dynamics/) because only it needs
// them; ipopt_second_derivatives_test checks them against central
// differences of System::Jacobians.
#ifndef KINOPLAN_STEERING_IPOPT_SECOND_DERIVATIVES_H_
#define KINOPLAN_STEERING_IPOPT_SECOND_DERIVATIVES_H_

#include <memory>

#include <Eigen/Core>

#include "dynamics/system.h"
#include "dynamics/types.h"

namespace kinoplan {

inline constexpr int kMaxPointDim = kMaxStateDim + kMaxControlDim;
// Over the stacked (x, u) of one point.
using PointHessian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   kMaxPointDim, kMaxPointDim>;

class DynamicsSecondDerivatives {
 public:
  virtual ~DynamicsSecondDerivatives() = default;
  // *H is resized to (n + m) x (n + m) and overwritten.
  virtual void WeightedHessian(const StateVector& x, const ControlVector& u,
                               const StateVector& mu, PointHessian* H) const = 0;
};

// The analytic second derivatives of `system`'s model, or nullptr when the
// model is not one of the known ones (callers fall back to quasi-Newton).
std::unique_ptr<DynamicsSecondDerivatives> MakeSecondDerivatives(const System& system);

}  // namespace kinoplan

#endif  // KINOPLAN_STEERING_IPOPT_SECOND_DERIVATIVES_H_
