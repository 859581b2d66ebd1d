// A scenario's `limits` (FORMAT.md) applied to a system's bounds: the
// generic part, knowing no system. Which state components `limits.velocity`
// bounds and what an unlimited component keeps are the system's business:
// each entry of the composition root's system table (planning/setup.cc)
// passes its own defaults and velocity indices.
//
//   // double integrator: unbounded by default, velocity = each of vx, vy
//   Bounds b = BoundsFromScenarioLimits(scenario, Bounds::Unbounded(4, 2), {2, 3});
//   // car: KinematicCar::DefaultBounds() by default, velocity = the speed
//   Bounds c = BoundsFromScenarioLimits(scenario, KinematicCar::DefaultBounds(),
//                                       {KinematicCar::kV});
//
// `limits.velocity` [lo, hi] replaces the bounds of every state index in
// `velocity_indices`; `limits.control[i]` replaces the bounds of control i
// (entries beyond the system's control dimension are ignored); everything
// not given keeps `defaults`.
#ifndef KINOPLAN_PLANNING_SCENARIO_LIMITS_H_
#define KINOPLAN_PLANNING_SCENARIO_LIMITS_H_

#include <initializer_list>

#include "collision/scenario.h"
#include "dynamics/system.h"

namespace kinoplan {

// Each velocity index must be a valid state index of `defaults` (checked).
Bounds BoundsFromScenarioLimits(const Scenario& scenario, Bounds defaults,
                                std::initializer_list<int> velocity_indices);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_SCENARIO_LIMITS_H_
