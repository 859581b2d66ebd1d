// Optimal free-final-time steering of the d-dimensional double integrator
// between two full states (Webb & van den Berg, "Kinodynamic RRT*", ICRA
// 2013, closed form specialised to a diagonal R).
//
//   using DI = DoubleIntegrator<2>;
//   DI::State x0, x1;  DI::Control r = DI::Control::Ones();  double w = 1;
//   double T;
//   double J = di::TpbvpCost<2>(x0, x1, r, w, &T);   // cost only: no allocation
//   di::Arc<2> arc = di::SolveTpbvp<2>(x0, x1, r, w);  // + u(t), x(t), samples
//
// Problem: x = [p; v] in R^2d, dp/dt = v, dv/dt = u, x(0) = x0, x(T) = x1,
// minimise J = integral_0^T (w + u'Ru) dt over u and T, R = diag(r), r > 0.
//
// Fixed T. With A = [0 I; 0 0], B = [0; I], the minimum of the energy part is
// d' G(T)^-1 d with d = x1 - e^{AT} x0 and G(T) = int_0^T e^{As} B R^-1 B'
// e^{A's} ds. R diagonal decouples the axes; per axis i (a = p1 - p0,
// dp = a - v0 T, dv = v1 - v0, s = v0 + v1):
//   G_i = (1/r_i) [T^3/3, T^2/2; T^2/2, T],
//   G_i^-1 = r_i [12/T^3, -6/T^2; -6/T^2, 4/T],
//   E_i(T) = r_i (12 dp^2/T^3 - 12 dp dv/T^2 + 4 dv^2/T)
//          = r_i (3 (2a - s T)^2 / T^3 + dv^2 / T)       (a sum of squares)
//          = r_i (12 a^2/T^3 - 12 a s/T^2 + (3 s^2 + dv^2)/T),
// and the optimal control is u_i(t) = [T - t, 1] G0^-1 [dp; dv] (r_i cancels):
//   u_i(0) = 6 dp/T^2 - 2 dv/T,   u_i(T) = -6 dp/T^2 + 4 dv/T,  linear between.
// So J(T) = w T + k1/T + k2/T^2 + k3/T^3 with
//   k3 = sum 12 r a^2,  k2 = -sum 12 r a s,  k1 = sum r (3 s^2 + dv^2),
// and dJ/dT = 0 <=> (times T^4) w T^4 - k1 T^2 - 2 k2 T - 3 k3 = 0: see
// double_integrator_free_time.h for how every positive root is found; the
// cost is the least sum-of-squares J over the local minima.
//
// Special cases (the contract):
//  - x0 == x1 exactly: cost 0, T = 0 (the empty arc; any T > 0 costs more).
//    Note x0 near but not equal to x1 with v0 != 0 needs a loop, cost > 0.
//  - w <= 0 and x0 != x1: +inf. Without a time cost the infimum is 0 as
//    T -> inf (reached at a finite T only by pure coasting targets), so there
//    is no optimum to return; planners need w > 0.
//  - Scale: J and T obey exact scaling identities (tested): positions x s^2
//    and velocities x s give J x s and T x s. Problems whose k's exceed
//    kRescaleAbove (distances beyond ~1e90, speeds beyond ~1e45) are solved
//    rescaled, so nothing overflows; non-finite input gives +inf. Position
//    differences so small that 12 r a^2 underflows (|a| < ~1e-150) may lose
//    a coasting arrival time (the cost returned is still the exact cost of
//    the returned T).
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TPBVP_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TPBVP_H_

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "dynamics/double_integrator.h"
#include "steering/double_integrator_arc.h"
#include "steering/double_integrator_free_time.h"

namespace kinoplan::di {

// J(T) for the fixed arrival time T > 0 (the sum-of-squares form).
template <int D>
double TpbvpCostAtTime(const typename DoubleIntegrator<D>::State& from,
                       const typename DoubleIntegrator<D>::State& to,
                       const typename DoubleIntegrator<D>::Control& r, double w, double T) {
  double energy = 0.0;
  for (int i = 0; i < D; ++i) {
    const double a = to[i] - from[i];
    const double s = from[D + i] + to[D + i];
    const double dv = to[D + i] - from[D + i];
    const double e = 2.0 * a - s * T;
    energy += r[i] * (3.0 * e * e / (T * T) + dv * dv);
  }
  return w * T + energy / T;
}

namespace internal {

template <int D>
double TpbvpCost(const typename DoubleIntegrator<D>::State& from,
                 const typename DoubleIntegrator<D>::State& to,
                 const typename DoubleIntegrator<D>::Control& r, double w, double* duration,
                 bool may_rescale) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (duration != nullptr) *duration = kInf;
  if (from == to) {
    if (duration != nullptr) *duration = 0.0;
    return 0.0;
  }
  if (!(w > 0.0)) return kInf;
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;
  for (int i = 0; i < D; ++i) {
    const double a = to[i] - from[i];
    const double s = from[D + i] + to[D + i];
    const double dv = to[D + i] - from[D + i];
    k3 += 12.0 * r[i] * a * a;
    k2 -= 12.0 * r[i] * a * s;
    k1 += r[i] * (3.0 * s * s + dv * dv);
  }
  if (!(k1 <= kRescaleAbove && std::abs(k2) <= kRescaleAbove && k3 <= kRescaleAbove)) {
    // Huge distances or speeds (or NaN): solve the problem with positions /
    // lam^2 and velocities / lam, whose J and T are those of this one / lam.
    if (!may_rescale) return kInf;
    double lam = 0.0;
    for (int i = 0; i < D; ++i) {
      lam = std::max({lam, std::sqrt(std::abs(to[i] - from[i])), std::abs(from[D + i]),
                      std::abs(to[D + i])});
    }
    if (!(lam > 0.0 && lam < kInf)) return kInf;
    typename DoubleIntegrator<D>::State f = from, t = to;
    f.template head<D>() /= lam;
    f.template head<D>() /= lam;
    t.template head<D>() /= lam;
    t.template head<D>() /= lam;
    f.template tail<D>() /= lam;
    t.template tail<D>() /= lam;
    double T = kInf;
    const double J = TpbvpCost<D>(f, t, r, w, &T, false);
    if (duration != nullptr) *duration = lam * T;
    return lam * J;
  }
  const FreeTimeCandidates c = FreeTimeLocalMinima(w, k1, k2, k3);
  double best = kInf, best_t = kInf;
  for (int j = 0; j < c.count; ++j) {
    if (!(c.time[j] > 0.0)) continue;
    const double J = TpbvpCostAtTime<D>(from, to, r, w, c.time[j]);
    if (J < best) {
      best = J;
      best_t = c.time[j];
    }
  }
  if (duration != nullptr) *duration = best_t;
  return best;
}

}  // namespace internal

// The optimal cost (and, if non-null, arrival time) from `from` to `to`;
// +inf when there is none (w <= 0, non-finite input). No allocation: the
// planners' hot loop.
template <int D>
double TpbvpCost(const typename DoubleIntegrator<D>::State& from,
                 const typename DoubleIntegrator<D>::State& to,
                 const typename DoubleIntegrator<D>::Control& r, double w,
                 double* duration = nullptr) {
  return internal::TpbvpCost<D>(from, to, r, w, duration, true);
}

// The minimum-energy arc for the fixed arrival time T > 0 (cost includes w T).
template <int D>
Arc<D> TpbvpArcAtTime(const typename DoubleIntegrator<D>::State& from,
                      const typename DoubleIntegrator<D>::State& to,
                      const typename DoubleIntegrator<D>::Control& r, double w, double T) {
  Arc<D> arc;
  arc.from = from;
  arc.to = to;
  arc.duration = T;
  for (int i = 0; i < D; ++i) {
    const double dp = to[i] - from[i] - from[D + i] * T;
    const double dv = to[D + i] - from[D + i];
    arc.u0[i] = (6.0 * dp / T - 2.0 * dv) / T;
    arc.u1[i] = (-6.0 * dp / T + 4.0 * dv) / T;
  }
  arc.cost = TpbvpCostAtTime<D>(from, to, r, w, T);
  return arc;
}

// The optimal arc (free T). Infeasible (cost +inf) when w <= 0 and from != to.
template <int D>
Arc<D> SolveTpbvp(const typename DoubleIntegrator<D>::State& from,
                  const typename DoubleIntegrator<D>::State& to,
                  const typename DoubleIntegrator<D>::Control& r, double w) {
  double T = 0.0;
  const double J = TpbvpCost<D>(from, to, r, w, &T);
  if (!(J < std::numeric_limits<double>::infinity())) {
    Arc<D> arc;
    arc.from = from;
    arc.to = to;
    return arc;  // cost +inf
  }
  if (T == 0.0) {
    Arc<D> arc;
    arc.from = from;
    arc.to = to;
    arc.cost = 0.0;
    return arc;
  }
  Arc<D> arc = TpbvpArcAtTime<D>(from, to, r, w, T);
  arc.cost = J;
  return arc;
}

}  // namespace kinoplan::di

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TPBVP_H_
