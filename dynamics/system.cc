#include "dynamics/system.h"

#include <cmath>
#include <limits>
#include <utility>

namespace kinoplan {

Bounds Bounds::Unbounded(int state_dim, int control_dim) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Bounds b;
  b.state_lower = StateVector::Constant(state_dim, -kInf);
  b.state_upper = StateVector::Constant(state_dim, kInf);
  b.control_lower = ControlVector::Constant(control_dim, -kInf);
  b.control_upper = ControlVector::Constant(control_dim, kInf);
  return b;
}

System::System(std::string name, int state_dim, int control_dim,
               std::array<int, 2> position_indices, Bounds bounds)
    : name_(std::move(name)),
      state_dim_(state_dim),
      control_dim_(control_dim),
      position_indices_(position_indices),
      bounds_(std::move(bounds)) {
  KINOPLAN_CHECK(state_dim_ > 0 && state_dim_ <= kMaxStateDim);
  KINOPLAN_CHECK(control_dim_ > 0 && control_dim_ <= kMaxControlDim);
  KINOPLAN_CHECK(bounds_.state_lower.size() == state_dim_ &&
                 bounds_.state_upper.size() == state_dim_);
  KINOPLAN_CHECK(bounds_.control_lower.size() == control_dim_ &&
                 bounds_.control_upper.size() == control_dim_);
  for (int i : position_indices_) KINOPLAN_CHECK(i >= 0 && i < state_dim_);
}

bool System::StateWithinBounds(const StateVector& x, double tolerance) const {
  KINOPLAN_CHECK(x.size() == state_dim_);
  for (int i = 0; i < state_dim_; ++i) {
    if (!std::isfinite(x[i])) return false;
    if (x[i] < bounds_.state_lower[i] - tolerance || x[i] > bounds_.state_upper[i] + tolerance)
      return false;
  }
  return true;
}

bool System::ControlWithinBounds(const ControlVector& u, double tolerance) const {
  KINOPLAN_CHECK(u.size() == control_dim_);
  for (int i = 0; i < control_dim_; ++i) {
    if (!std::isfinite(u[i])) return false;
    if (u[i] < bounds_.control_lower[i] - tolerance ||
        u[i] > bounds_.control_upper[i] + tolerance)
      return false;
  }
  return true;
}

ControlVector System::ClampControl(const ControlVector& u) const {
  KINOPLAN_CHECK(u.size() == control_dim_);
  return u.cwiseMax(bounds_.control_lower).cwiseMin(bounds_.control_upper);
}

}  // namespace kinoplan
