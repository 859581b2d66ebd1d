// Optimal free-final-time steering of the d-dimensional double integrator to
// a position, final velocity free ("partial final state", PFF: Zheng &
// Tsiotras' FMT*PFF).
//
//   using DI = DoubleIntegrator<2>;
//   DI::State x0;  Eigen::Vector2d p1;  DI::Control r = DI::Control::Ones();
//   double T;
//   double J = di::PffCost<2>(x0, p1, r, w, &T);   // cost only: no allocation
//   di::Arc<2> arc = di::SolvePff<2>(x0, p1, r, w);  // arc.to: the chosen end state
//   di::PffCostBatch<2>(states, p1, r, w, costs);    // columns of states, bit for bit
//
// Problem: as in double_integrator_tpbvp.h, but only the positions of the
// first K axes are fixed at T (p_i(T) = p1_i, i < K); the velocities, the
// positions of axes K..D-1 and T are free. (DoubleIntegrator<3> plans in a
// 2-D workspace: K = 2, the third axis is free and simply coasts.)
//
// Fixed T. Transversality for a free v(T) gives lambda_v(T) = 0, i.e.
// u(T) = 0. Directly: the fixed-T energy of axis i with final velocity v1 is
// (double_integrator_tpbvp.h, dp = Delta = p1 - p0 - v0 T, dv = v1 - v0)
//   E_i(dv) = r_i (12 Delta^2/T^3 - 12 Delta dv/T^2 + 4 dv^2/T),
// minimised at dv = 3 Delta / (2T), where it is
//   E_i = 3 r_i Delta_i(T)^2 / T^3,
// and u_i(t) = 3 Delta_i / T^2 (1 - t/T) (so u_i(T) = 0: transversality
// holds). Axes i >= K have u_i = 0. Hence
//   J(T) = w T + sum_{i<K} 3 r_i (a_i - v0_i T)^2 / T^3     (a = p1 - p0)
//        = w T + k1/T + k2/T^2 + k3/T^3,
//   k3 = sum 3 r a^2,  k2 = -sum 6 r a v0,  k1 = sum 3 r v0^2,
// and dJ/dT = 0 <=> w T^4 - k1 T^2 - 2 k2 T - 3 k3 = 0 (all positive roots,
// global minimum: double_integrator_free_time.h).
//
// Round trip (the paper's claim, tested): the full TPBVP to the chosen end
// state x1* returns the same cost and trajectory. For every T,
// J_full(T; x1*) >= J_pff(T) with equality at T* (v1* is optimal there), so
// min_T J_full(T; x1*) = J_full(T*; x1*) = J_pff(T*).
//
// Special cases: p0 == p1 on the fixed axes (exactly) gives cost 0, T = 0
// and the end state `from`; w <= 0 otherwise gives +inf (no optimum, see
// double_integrator_tpbvp.h), as does non-finite input. Scale: as in
// double_integrator_tpbvp.h (huge problems are solved rescaled).
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_PFF_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_PFF_H_

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "absl/types/span.h"
#include "base/check.h"
#include "dynamics/double_integrator.h"
#include "steering/double_integrator_arc.h"
#include "steering/double_integrator_free_time.h"

namespace kinoplan::di {

// J(T) for the fixed arrival time T > 0.
template <int D, int K = D>
double PffCostAtTime(const typename DoubleIntegrator<D>::State& from,
                     const Eigen::Matrix<double, K, 1>& target,
                     const typename DoubleIntegrator<D>::Control& r, double w, double T) {
  static_assert(K >= 1 && K <= D, "fixed axes");
  double energy = 0.0;
  for (int i = 0; i < K; ++i) {
    const double delta = target[i] - from[i] - from[D + i] * T;
    energy += r[i] * delta * delta;
  }
  return w * T + 3.0 * energy / (T * T * T);
}

namespace internal {

// The quartic's coefficients of the header for the fixed axes.
template <int D, int K>
void PffCoefficients(const typename DoubleIntegrator<D>::State& from,
                     const Eigen::Matrix<double, K, 1>& target,
                     const typename DoubleIntegrator<D>::Control& r, double* k1, double* k2,
                     double* k3) {
  *k1 = *k2 = *k3 = 0.0;
  for (int i = 0; i < K; ++i) {
    const double a = target[i] - from[i];
    const double v = from[D + i];
    *k3 += 3.0 * r[i] * a * a;
    *k2 -= 6.0 * r[i] * a * v;
    *k1 += 3.0 * r[i] * v * v;
  }
}

// Whether the coefficients need the rescaled problem (or are NaN).
inline bool PffNeedsRescale(double k1, double k2, double k3) {
  return !(k1 <= kRescaleAbove && std::abs(k2) <= kRescaleAbove && k3 <= kRescaleAbove);
}

// The least exact cost over the candidate times (first of ties), and its time.
template <int D, int K>
double PffBestCandidate(const typename DoubleIntegrator<D>::State& from,
                        const Eigen::Matrix<double, K, 1>& target,
                        const typename DoubleIntegrator<D>::Control& r, double w,
                        const FreeTimeCandidates& c, double* duration) {
  double best = std::numeric_limits<double>::infinity(), best_t = best;
  for (int j = 0; j < c.count; ++j) {
    if (!(c.time[j] > 0.0)) continue;
    const double J = PffCostAtTime<D, K>(from, target, r, w, c.time[j]);
    if (J < best) {
      best = J;
      best_t = c.time[j];
    }
  }
  if (duration != nullptr) *duration = best_t;
  return best;
}

template <int D, int K>
double PffCost(const typename DoubleIntegrator<D>::State& from,
               const Eigen::Matrix<double, K, 1>& target,
               const typename DoubleIntegrator<D>::Control& r, double w, double* duration,
               bool may_rescale) {
  static_assert(K >= 1 && K <= D, "fixed axes");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (duration != nullptr) *duration = kInf;
  if (from.template head<K>() == target) {
    if (duration != nullptr) *duration = 0.0;
    return 0.0;
  }
  if (!(w > 0.0)) return kInf;
  double k1, k2, k3;
  PffCoefficients<D, K>(from, target, r, &k1, &k2, &k3);
  if (PffNeedsRescale(k1, k2, k3)) {
    // Huge distances or speeds (or NaN): solve the problem with positions /
    // lam^2 and velocities / lam, whose J and T are those of this one / lam.
    if (!may_rescale) return kInf;
    double lam = 0.0;
    for (int i = 0; i < K; ++i) {
      lam = std::max({lam, std::sqrt(std::abs(target[i] - from[i])), std::abs(from[D + i])});
    }
    if (!(lam > 0.0 && lam < kInf)) return kInf;
    typename DoubleIntegrator<D>::State f = from;
    Eigen::Matrix<double, K, 1> p = target;
    f.template head<D>() /= lam;
    f.template head<D>() /= lam;
    f.template tail<D>() /= lam;
    p /= lam;
    p /= lam;
    double T = kInf;
    const double J = PffCost<D, K>(f, p, r, w, &T, false);
    if (duration != nullptr) *duration = lam * T;
    return lam * J;
  }
  return PffBestCandidate<D, K>(from, target, r, w, FreeTimeLocalMinima(w, k1, k2, k3),
                                duration);
}

}  // namespace internal

// The optimal cost (and, if non-null, arrival time) from `from` to the
// position `target` of the first K axes; +inf when there is none (w <= 0,
// non-finite input). No allocation: the planners' hot loop.
template <int D, int K = D>
double PffCost(const typename DoubleIntegrator<D>::State& from,
               const Eigen::Matrix<double, K, 1>& target,
               const typename DoubleIntegrator<D>::Control& r, double w,
               double* duration = nullptr) {
  return internal::PffCost<D, K>(from, target, r, w, duration, true);
}

// costs[i] = PffCost<D, 2>(from.col(i), target, r, w) for every column of
// `from` (2D x n states; costs has n entries), bit for bit: the columns are
// taken in chunks, their quartics solved in SIMD lanes
// (FreeTimeLocalMinimaBatch); coincident, rescaled and w <= 0 cases go
// through PffCost itself. With `durations` (n entries), durations[i] is
// PffCost's arrival time, bit for bit as well. No allocation.
template <int D>
void PffCostBatch(const Eigen::Ref<const Eigen::MatrixXd>& from, const Eigen::Vector2d& target,
                  const typename DoubleIntegrator<D>::Control& r, double w,
                  Eigen::Ref<Eigen::VectorXd> costs, double* durations = nullptr) {
  using State = typename DoubleIntegrator<D>::State;
  KINOPLAN_CHECK(from.rows() == 2 * D && from.cols() == costs.size())
      << from.rows() << " x " << from.cols() << " states, " << costs.size() << " costs";
  constexpr int kChunk = 64;
  double k1[kChunk], k2[kChunk], k3[kChunk];
  int column[kChunk];
  FreeTimeCandidates candidates[kChunk];
  for (Eigen::Index begin = 0; begin < from.cols(); begin += kChunk) {
    const Eigen::Index end = std::min<Eigen::Index>(begin + kChunk, from.cols());
    int m = 0;  // the chunk's columns for the lanes, in order
    for (Eigen::Index i = begin; i < end; ++i) {
      const State x = from.col(i);
      if (w > 0.0 && !(x.template head<2>() == target)) {
        internal::PffCoefficients<D, 2>(x, target, r, &k1[m], &k2[m], &k3[m]);
        if (!internal::PffNeedsRescale(k1[m], k2[m], k3[m])) {
          column[m++] = static_cast<int>(i);
          continue;
        }
      }
      costs[i] = PffCost<D, 2>(x, target, r, w, durations != nullptr ? &durations[i] : nullptr);
    }
    FreeTimeLocalMinimaBatch(w, absl::MakeConstSpan(k1, m), absl::MakeConstSpan(k2, m),
                             absl::MakeConstSpan(k3, m), absl::MakeSpan(candidates, m));
    for (int j = 0; j < m; ++j) {
      const State x = from.col(column[j]);
      costs[column[j]] = internal::PffBestCandidate<D, 2>(
          x, target, r, w, candidates[j],
          durations != nullptr ? &durations[column[j]] : nullptr);
    }
  }
}

// The minimum-energy arc for the fixed arrival time T > 0; arc.to is the
// chosen end state (positions of the fixed axes exactly `target`).
template <int D, int K = D>
Arc<D> PffArcAtTime(const typename DoubleIntegrator<D>::State& from,
                    const Eigen::Matrix<double, K, 1>& target,
                    const typename DoubleIntegrator<D>::Control& r, double w, double T) {
  Arc<D> arc;
  arc.from = from;
  arc.duration = T;
  for (int i = 0; i < D; ++i) {
    const double v0 = from[D + i];
    if (i < K) {
      const double delta = target[i] - from[i] - v0 * T;
      arc.u0[i] = 3.0 * delta / (T * T);
      arc.to[i] = target[i];
      arc.to[D + i] = v0 + 1.5 * delta / T;
    } else {
      arc.u0[i] = 0.0;
      arc.to[i] = from[i] + v0 * T;
      arc.to[D + i] = v0;
    }
    arc.u1[i] = 0.0;
  }
  arc.cost = PffCostAtTime<D, K>(from, target, r, w, T);
  return arc;
}

// The optimal arc (free T and final velocity). Infeasible (cost +inf) when
// w <= 0 and the positions differ.
template <int D, int K = D>
Arc<D> SolvePffWithCost(const typename DoubleIntegrator<D>::State& from,
                        const Eigen::Matrix<double, K, 1>& target,
                        const typename DoubleIntegrator<D>::Control& r, double w, double J,
                        double T);

template <int D, int K = D>
Arc<D> SolvePff(const typename DoubleIntegrator<D>::State& from,
                const Eigen::Matrix<double, K, 1>& target,
                const typename DoubleIntegrator<D>::Control& r, double w) {
  double T = 0.0;
  const double J = PffCost<D, K>(from, target, r, w, &T);
  return SolvePffWithCost<D, K>(from, target, r, w, J, T);
}

// SolvePff given what PffCost returned for the same arguments (J and its
// arrival time T, e.g. from PffCostBatch's durations): the same arc, bit for
// bit, without solving the quartic again.
template <int D, int K>
Arc<D> SolvePffWithCost(const typename DoubleIntegrator<D>::State& from,
                        const Eigen::Matrix<double, K, 1>& target,
                        const typename DoubleIntegrator<D>::Control& r, double w, double J,
                        double T) {
  if (!(J < std::numeric_limits<double>::infinity()) || T == 0.0) {
    Arc<D> arc;
    arc.from = from;
    arc.to = from;
    if (T == 0.0) arc.cost = 0.0;
    return arc;
  }
  Arc<D> arc = PffArcAtTime<D, K>(from, target, r, w, T);
  arc.cost = J;
  return arc;
}

}  // namespace kinoplan::di

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_PFF_H_
