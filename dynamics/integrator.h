// Fixed-step Runge-Kutta 4 under a first-order-hold control.
//
//   StateVector y = Rk4Step(car, x, u0, u1, h);      // any System
//   KinematicCar::State y = Rk4StepFixed<KinematicCar>(x, u0, u1, h);  // hot loops
//   StateVector y = Rk4Integrate(car, x, u0, u1, T, substeps);
//
// The control is linear in time over the step, u(t) = u0 + (u1 - u0) t / h
// (u0 == u1 gives a zero-order hold); RK4 evaluates it at t = 0, h/2, h.
// The global error is O(h^4): halving h divides it by 16.
#ifndef KINOPLAN_DYNAMICS_INTEGRATOR_H_
#define KINOPLAN_DYNAMICS_INTEGRATOR_H_

#include "dynamics/system.h"
#include "dynamics/types.h"

namespace kinoplan {

StateVector Rk4Step(const System& system, const StateVector& x, const ControlVector& u0,
                    const ControlVector& u1, double h);

// `substeps` equal RK4 steps over [0, T] with u linear from u0 to u1 over [0, T].
StateVector Rk4Integrate(const System& system, const StateVector& x, const ControlVector& u0,
                         const ControlVector& u1, double T, int substeps);

// The same step for a model with a static `F(State, Control)` and
// fixed-size types (no virtual call, no dynamic sizes).
template <class Model>
typename Model::State Rk4StepFixed(const typename Model::State& x,
                                   const typename Model::Control& u0,
                                   const typename Model::Control& u1, double h) {
  const typename Model::Control um = 0.5 * (u0 + u1);
  const typename Model::State k1 = Model::F(x, u0);
  const typename Model::State k2 = Model::F(x + (0.5 * h) * k1, um);
  const typename Model::State k3 = Model::F(x + (0.5 * h) * k2, um);
  const typename Model::State k4 = Model::F(x + h * k3, u1);
  return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_INTEGRATOR_H_
