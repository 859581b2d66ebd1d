#include "steering/ipopt_second_derivatives.h"

#include <cmath>

#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"

namespace kinoplan {
namespace {

class LinearSecondDerivatives final : public DynamicsSecondDerivatives {
 public:
  void WeightedHessian(const StateVector& x, const ControlVector& u, const StateVector&,
                       PointHessian* H) const override {
    H->setZero(x.size() + u.size(), x.size() + u.size());
  }
};

class CarSecondDerivatives final : public DynamicsSecondDerivatives {
 public:
  void WeightedHessian(const StateVector& x, const ControlVector& u, const StateVector& mu,
                       PointHessian* H) const override {
    H->setZero(x.size() + u.size(), x.size() + u.size());
    constexpr int th = KinematicCar::kTheta, v = KinematicCar::kV;
    const double c = std::cos(x[th]), s = std::sin(x[th]);
    const double mx = mu[KinematicCar::kX], my = mu[KinematicCar::kY];
    (*H)(th, th) = -x[v] * (mx * c + my * s);
    (*H)(th, v) = (*H)(v, th) = -mx * s + my * c;
  }
};

}  // namespace

std::unique_ptr<DynamicsSecondDerivatives> MakeSecondDerivatives(const System& system) {
  if (dynamic_cast<const KinematicCar*>(&system) != nullptr) {
    return std::make_unique<CarSecondDerivatives>();
  }
  if (dynamic_cast<const DoubleIntegrator<2>*>(&system) != nullptr ||
      dynamic_cast<const DoubleIntegrator<3>*>(&system) != nullptr ||
      dynamic_cast<const DoubleIntegrator<4>*>(&system) != nullptr) {
    return std::make_unique<LinearSecondDerivatives>();
  }
  return nullptr;
}

}  // namespace kinoplan
