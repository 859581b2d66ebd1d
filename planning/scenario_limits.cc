#include "planning/scenario_limits.h"

#include "base/check.h"

namespace kinoplan {

Bounds BoundsFromScenarioLimits(const Scenario& s, Bounds b,
                                std::initializer_list<int> velocity_indices) {
  if (s.velocity_limits) {
    for (int i : velocity_indices) {
      KINOPLAN_CHECK(i >= 0 && i < b.state_lower.size() && i < b.state_upper.size())
          << "velocity index " << i;
      b.state_lower[i] = (*s.velocity_limits)[0];
      b.state_upper[i] = (*s.velocity_limits)[1];
    }
  }
  for (size_t i = 0; i < s.control_limits.size() && i < static_cast<size_t>(b.control_lower.size());
       ++i) {
    b.control_lower[i] = s.control_limits[i][0];
    b.control_upper[i] = s.control_limits[i][1];
  }
  return b;
}

}  // namespace kinoplan
