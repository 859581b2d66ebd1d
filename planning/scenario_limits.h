// A scenario's `limits` (FORMAT.md) as the bounds of its system.
//
//   Bounds b = DoubleIntegratorBoundsFromScenario(scenario);
//   DoubleIntegrator2D di(b);
//
// Double integrator: `limits.velocity` bounds each velocity component and
// `limits.control[i]` control i; what is not given is unbounded. Car:
// `limits.velocity` bounds the speed and `limits.control` [[omega], [a]];
// what is not given keeps KinematicCar::DefaultBounds() (|v|, |omega|, |a| <= 2).
#ifndef KINOPLAN_PLANNING_SCENARIO_LIMITS_H_
#define KINOPLAN_PLANNING_SCENARIO_LIMITS_H_

#include "collision/scenario.h"
#include "dynamics/system.h"

namespace kinoplan {

Bounds DoubleIntegratorBoundsFromScenario(const Scenario& scenario);
Bounds CarBoundsFromScenario(const Scenario& scenario);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_SCENARIO_LIMITS_H_
