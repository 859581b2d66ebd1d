// A sampled trajectory (t, x, u) and the operations every planner and
// checker needs on it.
//
//   Trajectory traj;
//   traj.Append(0.0, x0, u0);
//   traj.Append(0.05, x1, u1);
//   double J = TrajectoryCost(cost, traj);             // exact for this convention
//   std::vector<StateVector> xs = Resimulate(car, traj, 0.01);
//
// Convention (the one result.json uses):
//  - t is non-decreasing; x[i] is the state and u[i] the control at t[i].
//  - On an interval with t[i] < t[i+1] the control is linear in time from
//    u[i] to u[i+1] (first-order hold); u[i] == u[i+1] is a zero-order hold.
//  - A jump of the control at time t is two samples with the same t and the
//    same x: u before the jump, then u after it. Nothing else may repeat t.
#ifndef KINOPLAN_DYNAMICS_TRAJECTORY_H_
#define KINOPLAN_DYNAMICS_TRAJECTORY_H_

#include <vector>

#include "absl/status/status.h"
#include "dynamics/running_cost.h"
#include "dynamics/system.h"
#include "dynamics/types.h"

namespace kinoplan {

struct Trajectory {
  std::vector<double> t;
  std::vector<StateVector> x;
  std::vector<ControlVector> u;

  int size() const { return static_cast<int>(t.size()); }
  bool empty() const { return t.empty(); }
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }
  void clear() {
    t.clear();
    x.clear();
    u.clear();
  }
  void reserve(int samples) {
    t.reserve(samples);
    x.reserve(samples);
    u.reserve(samples);
  }
  void Append(double time, const StateVector& state, const ControlVector& control) {
    t.push_back(time);
    x.push_back(state);
    u.push_back(control);
  }
  // The same from fixed-size vectors (e.g. KinematicCar::State / Control),
  // built in place: a StateVector copy is a memmove call.
  template <class X, class U>
  void Append(double time, const Eigen::MatrixBase<X>& state,
              const Eigen::MatrixBase<U>& control) {
    t.push_back(time);
    x.emplace_back(state);
    u.emplace_back(control);
  }
  // Appends `next`, shifted in time so that it starts at this trajectory's
  // end. `next.x[0]` must equal this trajectory's last state (checked to
  // `continuity_tolerance`); the boundary sample is kept once when the
  // control is continuous there, twice (a jump) when it is not.
  void Concatenate(const Trajectory& next, double continuity_tolerance = 1e-9);
};

// OK, or InvalidArgument naming the first broken rule of the convention
// (sizes, dimensions, finite values, non-decreasing t, repeated t with
// different x).
absl::Status ValidateTrajectory(const System& system, const Trajectory& traj);

// Integral of the running cost along the trajectory's own controls; exact
// under the first-order-hold convention.
double TrajectoryCost(const RunningCost& cost, const Trajectory& traj);

// Re-simulates from traj.x[0] with the trajectory's own controls (RK4, steps
// of at most `max_step`); returns the simulated state at every sample time.
std::vector<StateVector> Resimulate(const System& system, const Trajectory& traj,
                                    double max_step);

// The control at time `time` under the convention (the later one at a
// jump); clamps to the first / last sample outside [t.front(), t.back()].
ControlVector ControlAt(const Trajectory& traj, double time);

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_TRAJECTORY_H_
