// The running cost c(x, u) = w_t + u' R u with R = diag(r), as in scenario
// files' `cost` field. The cost of a trajectory is its integral over time.
//
//   RunningCost c{1.0, ControlVector::Ones(2)};
//   double rate = c.Rate(u);   // w_t + sum r_i u_i^2
#ifndef KINOPLAN_DYNAMICS_RUNNING_COST_H_
#define KINOPLAN_DYNAMICS_RUNNING_COST_H_

#include "absl/status/status.h"
#include "dynamics/types.h"

namespace kinoplan {

struct RunningCost {
  double time_weight = 1.0;     // w_t >= 0 (cost per second)
  ControlVector control_weight;  // diag(R), each > 0

  double Rate(const ControlVector& u) const {
    return time_weight + u.dot(control_weight.cwiseProduct(u));
  }
  // Exact integral over [0, h] of the rate for u linear from u0 to u1.
  double IntegralLinear(const ControlVector& u0, const ControlVector& u1, double h) const {
    const ControlVector r = control_weight;
    const double quad = (u0.dot(r.cwiseProduct(u0)) + u0.dot(r.cwiseProduct(u1)) +
                         u1.dot(r.cwiseProduct(u1))) / 3.0;
    return h * (time_weight + quad);
  }
  // InvalidArgument unless w_t >= 0, every r_i > 0, all finite, dim matches.
  absl::Status Validate(int control_dim) const;
};

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_RUNNING_COST_H_
