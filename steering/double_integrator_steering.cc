#include "steering/double_integrator_steering.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace kinoplan {

absl::Status DoubleIntegratorSteeringOptions::Validate() const {
  if (!std::isfinite(sample_dt) || !(sample_dt > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "DoubleIntegratorSteeringOptions.sample_dt must be finite and > 0, got ", sample_dt));
  }
  return absl::OkStatus();
}

template class DoubleIntegratorSteering<2>;
template class DoubleIntegratorSteering<3>;

}  // namespace kinoplan
