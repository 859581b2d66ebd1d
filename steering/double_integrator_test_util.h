// Independent checks shared by the double-integrator steering tests: RK4
// integration of an arc's control, a quadrature of its running cost, the
// Gramian form of the fixed-time cost built from the matrices (not from the
// per-axis closed form), and a brute-force minimisation over T.
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TEST_UTIL_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TEST_UTIL_H_

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "base/golden_section.h"
#include "dynamics/double_integrator.h"
#include "dynamics/integrator.h"
#include "steering/double_integrator_arc.h"

namespace kinoplan::di::testing {

template <int D>
using StateT = typename DoubleIntegrator<D>::State;
template <int D>
using ControlT = typename DoubleIntegrator<D>::Control;

// Positions uniform in [-pos, pos], velocities in [-vel, vel].
template <int D>
StateT<D> RandomState(std::mt19937_64& rng, double pos, double vel) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StateT<D> x;
  for (int i = 0; i < D; ++i) x[i] = pos * u(rng);
  for (int i = 0; i < D; ++i) x[D + i] = vel * u(rng);
  return x;
}

// Weights in [lo, hi], log-uniform.
template <int D>
ControlT<D> RandomWeights(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  ControlT<D> r;
  for (int i = 0; i < D; ++i) r[i] = std::exp(u(rng));
  return r;
}

// x(T) by `steps` RK4 steps of the arc's own control.
template <int D>
StateT<D> IntegrateRk4(const Arc<D>& arc, int steps) {
  StateT<D> x = arc.from;
  const double h = arc.duration / steps;
  for (int k = 0; k < steps; ++k) {
    x = Rk4StepFixed<DoubleIntegrator<D>>(x, arc.ControlAt(k * h), arc.ControlAt((k + 1) * h),
                                          h);
  }
  return x;
}

// Composite Simpson quadrature of w + u'Ru along the arc.
template <int D>
double QuadratureCost(const Arc<D>& arc, const ControlT<D>& r, double w, int panels = 1000) {
  const double T = arc.duration;
  if (!(T > 0)) return 0.0;
  auto rate = [&](double t) {
    const ControlT<D> u = arc.ControlAt(t);
    return w + u.dot(r.cwiseProduct(u));
  };
  const double h = T / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double a = k * h;
    sum += h / 6.0 * (rate(a) + 4.0 * rate(a + 0.5 * h) + rate(a + h));
  }
  return sum;
}

// w T + d' G(T)^-1 d with d = x1 - e^{AT} x0 and G = int_0^T e^{As} B R^-1 B'
// e^{A's} ds assembled from the 2D x 2D matrices (e^{As} = I + A s since
// A^2 = 0; Simpson is exact for the quadratic integrand).
template <int D>
double GramianCostAtTime(const StateT<D>& x0, const StateT<D>& x1, const ControlT<D>& r,
                         double w, double T) {
  using M = Eigen::Matrix<double, 2 * D, 2 * D>;
  using Bm = Eigen::Matrix<double, 2 * D, D>;
  M A = M::Zero();
  A.template block<D, D>(0, D).setIdentity();
  Bm B = Bm::Zero();
  B.template block<D, D>(D, 0).setIdentity();
  const Eigen::Matrix<double, D, D> Rinv = r.cwiseInverse().asDiagonal();
  auto integrand = [&](double s) {
    const M E = M::Identity() + A * s;
    return M(E * B * Rinv * B.transpose() * E.transpose());
  };
  const M G = T / 6.0 * (integrand(0.0) + 4.0 * integrand(0.5 * T) + integrand(T));
  const StateT<D> d = x1 - (M::Identity() + A * T) * x0;
  return w * T + d.dot(G.ldlt().solve(d));
}

// Minimum of J over T > 0 by a log-spaced scan of [lo, hi] and golden-section
// refinement around the best sample. Returns J; *t_best the minimiser.
inline double BruteForceMinimum(const std::function<double(double)>& J, double lo, double hi,
                                double* t_best, int scan = 4000) {
  double best = std::numeric_limits<double>::infinity();
  int arg = 0;
  const double ratio = std::pow(hi / lo, 1.0 / scan);
  for (int k = 0; k <= scan; ++k) {
    const double v = J(lo * std::pow(ratio, k));
    if (v < best) {
      best = v;
      arg = k;
    }
  }
  const double a = lo * std::pow(ratio, std::max(0, arg - 1));
  const double b = lo * std::pow(ratio, std::min(scan, arg + 1));
  const double t = GoldenSectionMinimize(J, a, b, /*abs_tol=*/0.0, /*rel_tol=*/1e-15,
                                         /*max_iterations=*/200);
  const double v = J(t);
  if (t_best != nullptr) *t_best = v < best ? t : lo * std::pow(ratio, arg);
  return std::min(v, best);
}

// max |x - y| / scale (scale: the size of the problem, e.g. max |x0|, |x1|).
template <class V>
double ScaledErr(const V& x, const V& y, double scale) {
  return (x - y).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

}  // namespace kinoplan::di::testing

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_TEST_UTIL_H_
