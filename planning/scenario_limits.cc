#include "planning/scenario_limits.h"

#include <initializer_list>

#include "dynamics/kinematic_car.h"

namespace kinoplan {
namespace {

// Velocity limits on `velocity_indices`, control limits in order.
void ApplyLimits(const Scenario& s, std::initializer_list<int> velocity_indices, Bounds* b) {
  if (s.velocity_limits) {
    for (int i : velocity_indices) {
      b->state_lower[i] = (*s.velocity_limits)[0];
      b->state_upper[i] = (*s.velocity_limits)[1];
    }
  }
  for (size_t i = 0; i < s.control_limits.size() && i < static_cast<size_t>(b->control_lower.size());
       ++i) {
    b->control_lower[i] = s.control_limits[i][0];
    b->control_upper[i] = s.control_limits[i][1];
  }
}

}  // namespace

Bounds DoubleIntegratorBoundsFromScenario(const Scenario& scenario) {
  Bounds b = Bounds::Unbounded(4, 2);
  ApplyLimits(scenario, {2, 3}, &b);
  return b;
}

Bounds CarBoundsFromScenario(const Scenario& scenario) {
  Bounds b = KinematicCar::DefaultBounds();
  ApplyLimits(scenario, {KinematicCar::kV}, &b);
  return b;
}

}  // namespace kinoplan
