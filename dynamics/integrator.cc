#include "dynamics/integrator.h"

namespace kinoplan {

StateVector Rk4Step(const System& system, const StateVector& x, const ControlVector& u0,
                    const ControlVector& u1, double h) {
  const ControlVector um = 0.5 * (u0 + u1);
  const StateVector k1 = system.Derivative(x, u0);
  const StateVector k2 = system.Derivative(x + (0.5 * h) * k1, um);
  const StateVector k3 = system.Derivative(x + (0.5 * h) * k2, um);
  const StateVector k4 = system.Derivative(x + h * k3, u1);
  return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

StateVector Rk4Integrate(const System& system, const StateVector& x, const ControlVector& u0,
                         const ControlVector& u1, double T, int substeps) {
  KINOPLAN_CHECK(substeps >= 1);
  const double h = T / substeps;
  StateVector y = x;
  for (int k = 0; k < substeps; ++k) {
    const double a = static_cast<double>(k) / substeps;
    const double b = static_cast<double>(k + 1) / substeps;
    const ControlVector ua = u0 + a * (u1 - u0);
    const ControlVector ub = u0 + b * (u1 - u0);
    y = Rk4Step(system, y, ua, ub, h);
  }
  return y;
}

}  // namespace kinoplan
