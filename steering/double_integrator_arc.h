// One optimal double-integrator arc: a control linear in time on [0, T].
//
//   di::Arc<2> arc = di::SolveTpbvp<2>(x0, x1, r, w);   // or di::SolvePff
//   DoubleIntegrator2D::Control u = arc.ControlAt(0.3);
//   DoubleIntegrator2D::State x = arc.StateAt(0.3);
//   Trajectory traj;
//   arc.Sample(0.05, &traj);    // t = 0, ..., T, at most 0.05 apart
//
// Every minimum-energy arc of the double integrator (fixed or free final
// velocity, any fixed T) has a control linear in t: u(t) = u0 + (u1 - u0) t/T
// (Pontryagin: the costate of v is affine in t). So the state at any t is the
// exact flow of DoubleIntegrator<D>::PropagateExact from `from` with u linear
// from u0 to u(t), and the first-order-hold convention of
// dynamics/trajectory.h reproduces the arc exactly: TrajectoryCost of the
// samples equals `cost` and Resimulate returns the samples (to rounding).
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_ARC_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_ARC_H_

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "base/check.h"
#include "dynamics/double_integrator.h"
#include "dynamics/trajectory.h"

namespace kinoplan::di {

template <int D>
struct Arc {
  using State = typename DoubleIntegrator<D>::State;
  using Control = typename DoubleIntegrator<D>::Control;

  State from = State::Zero();    // x(0)
  State to = State::Zero();      // x(T): the target (TPBVP) or the chosen end (PFF)
  Control u0 = Control::Zero();  // u(0)
  Control u1 = Control::Zero();  // u(T)
  double duration = 0.0;         // T >= 0 (0: from already is the target)
  // Integral of w_t + u'Ru over [0, T]; +inf when there is no optimal arc
  // (then the other fields are unspecified).
  double cost = std::numeric_limits<double>::infinity();

  bool feasible() const { return std::isfinite(cost); }

  // u(t), clamped to [0, T].
  Control ControlAt(double t) const {
    if (!(duration > 0.0) || t <= 0.0) return u0;
    if (t >= duration) return u1;
    return u0 + (t / duration) * (u1 - u0);
  }

  // x(t): `from` for t <= 0, `to` for t >= T, the exact flow in between.
  State StateAt(double t) const {
    if (t <= 0.0 || !(duration > 0.0)) return from;
    if (t >= duration) return to;
    return DoubleIntegrator<D>::PropagateExact(from, u0, ControlAt(t), t);
  }

  // Overwrites `out` (reusing its capacity) with samples at t_k = k T / n,
  // n = max(1, ceil(T / max_dt)): x[0] == from and x.back() == to exactly,
  // the others from the exact flow. A zero-duration arc is one sample.
  void Sample(double max_dt, Trajectory* out) const {
    KINOPLAN_CHECK(out != nullptr && max_dt > 0.0);
    KINOPLAN_CHECK(feasible()) << "sampling an infeasible arc";
    out->clear();
    if (!(duration > 0.0)) {
      out->Append(0.0, from, u0);
      return;
    }
    const double cells = std::ceil(duration / max_dt * (1.0 - 1e-12));
    KINOPLAN_CHECK(cells <= 1e8) << "sampling " << cells << " cells";
    const int n = std::max(1, static_cast<int>(cells));
    out->t.reserve(n + 1);
    out->x.reserve(n + 1);
    out->u.reserve(n + 1);
    // Built in place from the fixed-size values (Trajectory::Append would
    // convert each to a temporary StateVector and copy that: a memmove call
    // per sample).
    auto append = [out](double t, const State& x, const Control& u) {
      out->t.push_back(t);
      out->x.emplace_back(x);
      out->u.emplace_back(u);
    };
    append(0.0, from, u0);
    const double h = duration / n;
    for (int k = 1; k < n; ++k) {
      const double t = k * h;
      const Control u = u0 + (t / duration) * (u1 - u0);
      append(t, DoubleIntegrator<D>::PropagateExact(from, u0, u, t), u);
    }
    append(duration, to, u1);
  }
};

}  // namespace kinoplan::di

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_ARC_H_
