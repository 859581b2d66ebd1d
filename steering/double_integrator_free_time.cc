#include "steering/double_integrator_free_time.h"

#include <algorithm>
#include <cmath>

#include "absl/types/span.h"
#include "base/check.h"

// The four-lane vectors below are passed and returned by value between
// functions of this file only (internal linkage): the ABI note GCC gives for
// 32-byte vectors without -mavx does not concern us.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace kinoplan::di {
namespace {

// Enough for quadratic convergence from any start we use; a near-double root
// converges linearly, and the iterate after the cap is still a usable time
// (the caller reports the exact cost of whatever time it picks).
constexpr int kMaxNewton = 100;
// Relative step below which a bracketing run has converged.
constexpr double kRelStep = 1e-15;
// Relative Newton step after which the iterate is final: the error after a
// step of size h is ~ h^2 f''/(2 f'), i.e. ~1e-18 relative for a simple root
// (T only enters the cost at second order at a minimum, and the reported cost
// is always the exact cost of the reported T).
constexpr double kRelStepConverged = 1e-9;
constexpr double kRelStepConvergedHalley = 1e-6;

// The polynomials, for one problem (V = double) or four lanes (V = Lanes):
// the same expressions, so every lane rounds as the scalar does.
template <typename V>
struct QuarticOf {
  V w, k1, k2, k3;
  // f(T) = w T^4 - k1 T^2 - 2 k2 T - 3 k3 = T^4 dJ/dT.
  V F(V T) const { return ((w * T * T - k1) * T - 2.0 * k2) * T - 3.0 * k3; }
  // f'(T) = 4 w T^3 - 2 k1 T - 2 k2.
  V DF(V T) const { return (4.0 * w * T * T - 2.0 * k1) * T - 2.0 * k2; }
  // f''(T) = 12 w T^2 - 2 k1.
  V D2F(V T) const { return 12.0 * w * T * T - 2.0 * k1; }
};
using Quartic = QuarticOf<double>;

// Newton from `x` (f(x) < 0, left of the root) rightwards while f is concave
// and increasing; false when the run leaves [x, limit] or f stops rising
// (no root there).
bool NewtonFromLeft(const Quartic& q, double x, double limit, double* root) {
  for (int it = 0; it < kMaxNewton; ++it) {
    const double fx = q.F(x);
    if (fx >= 0.0) break;
    const double d = q.DF(x);
    if (!(d > 0.0)) return false;
    const double step = -fx / d;
    const double next = x + step;
    if (next > limit) return false;
    x = next;
    if (step <= kRelStepConverged * x) break;
  }
  *root = x;
  return true;
}

// The largest root of f in the convex part [limit, inf), from `x`
// (x >= limit). On the convex part f' increases, so any point there with
// f' > 0 lies on the branch where f increases, right of f's minimum: call
// such a point valid. From a valid point, a Newton step lands right of the
// root (a tangent of a convex function is below it) at a point that is valid
// unless the branch has no root (then the step leaves the convex part or
// crosses the minimum). Each iteration tries the Halley step (cubic
// convergence: ~3 iterations from our first guess) and falls back to the
// Newton step when the Halley point is not valid. False when x is not valid
// (the caller then starts from an upper bound) or there is no root in the
// convex part.
bool RootConvex(const Quartic& q, double x, double limit, double* root) {
  double fx = q.F(x), d = q.DF(x);
  if (!(d > 0.0)) return false;
  for (int it = 0; it < kMaxNewton && fx != 0.0; ++it) {
    // Halley: step = 2 f f' / (2 f'^2 - f f''), when that is at most twice
    // Newton's step f / f' (i.e. f'^2 > f f''); else Newton.
    const double dd = d * d, ff2 = fx * q.D2F(x);
    const bool use_halley = dd > ff2;
    const double step = use_halley ? 2.0 * fx * d / (2.0 * dd - ff2) : fx / d;
    double next = x - step;
    // Converged: the error after a step of size h is ~h^3 (Halley) or ~h^2
    // (Newton), and so small a step cannot leave the valid branch.
    if (std::abs(step) <= (use_halley ? kRelStepConvergedHalley : kRelStepConverged) * next) {
      x = next;
      break;
    }
    double f_next = 0.0, d_next = 0.0;
    if (next >= limit) {
      f_next = q.F(next);
      d_next = q.DF(next);
    }
    if (!(next >= limit && d_next > 0.0)) {
      // The Halley point is not valid: take the Newton point.
      if (!use_halley) return false;
      next = x - fx / d;
      if (!(next >= limit)) return false;
      f_next = q.F(next);
      d_next = q.DF(next);
      if (!(d_next > 0.0)) return false;
    }
    x = next;
    fx = f_next;
    d = d_next;
  }
  *root = x;
  return true;
}

// A root of f in [lo, hi] with f(lo) <= 0 <= f(hi), by bisection.
double Bisect(const Quartic& q, double lo, double hi) {
  for (int it = 0; it < 2000 && hi - lo > kRelStep * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (q.F(mid) <= 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// ---- Four problems at once (FreeTimeLocalMinimaBatch) ----
// GCC / Clang vector extensions: four doubles, one AVX register with
// -march=native, two SSE2 registers in the portable build. Each lane runs
// the scalar functions above operation for operation (a finished lane is
// frozen by a mask while the others iterate), so it rounds exactly as they
// do; what the lanes do not cover (the rare paths) the caller recomputes
// with the scalar FreeTimeLocalMinima.
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));
using Mask = decltype(Lanes{} < Lanes{});

bool Any(const Mask& m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }

// NewtonFromLeft(q, 0, limit, root) on the lanes `run`; *found: the lanes
// where it returns true.
void NewtonFromLeftLanes(const QuarticOf<Lanes>& q, const Lanes& limit, Mask run, Lanes* root,
                         Mask* found) {
  const Lanes zero{};
  Lanes x{};
  Mask ok{};
  for (int it = 0; it < kMaxNewton && Any(run); ++it) {
    const Lanes fx = q.F(x);
    const Mask at_root = fx >= zero;
    ok |= run & at_root;
    run &= ~at_root;
    const Lanes d = q.DF(x);
    run &= d > zero;
    const Lanes step = -fx / d;
    const Lanes next = x + step;
    run &= ~(next > limit);
    x = run ? next : x;
    const Mask converged = run & (step <= kRelStepConverged * x);
    ok |= converged;
    run &= ~converged;
  }
  *root = x;
  *found = ok | run;  // the lanes still running reached the iteration cap
}

// RootConvex(q, x, limit, root) on the lanes `run`; *found: the lanes where
// it returns true.
void RootConvexLanes(const QuarticOf<Lanes>& q, Lanes x, const Lanes& limit, Mask run,
                     Lanes* root, Mask* found) {
  constexpr double h = kRelStepConvergedHalley, n = kRelStepConverged;
  const Lanes zero{}, halley_tol{h, h, h, h}, newton_tol{n, n, n, n};
  Lanes fx = q.F(x), d = q.DF(x);
  run &= d > zero;
  Mask ok{};
  for (int it = 0; it < kMaxNewton && Any(run); ++it) {
    const Mask at_root = fx == zero;  // the scalar loop's condition
    ok |= run & at_root;
    run &= ~at_root;
    const Lanes dd = d * d, ff2 = fx * q.D2F(x);
    const Mask halley = dd > ff2;
    const Lanes step = halley ? 2.0 * fx * d / (2.0 * dd - ff2) : fx / d;
    Lanes next = x - step;
    const Lanes abs_step = step < zero ? -step : step;
    const Mask converged = run & (abs_step <= (halley ? halley_tol : newton_tol) * next);
    x = converged ? next : x;
    ok |= converged;
    run &= ~converged;
    Lanes f_next = q.F(next), d_next = q.DF(next);
    const Mask invalid = run & ~((next >= limit) & (d_next > zero));
    run &= ~(invalid & ~halley);  // an invalid Newton point: no root
    const Lanes newton = x - fx / d;
    const Lanes f_newton = q.F(newton), d_newton = q.DF(newton);
    run &= ~(invalid & ~((newton >= limit) & (d_newton > zero)));
    next = invalid ? newton : next;
    f_next = invalid ? f_newton : f_next;
    d_next = invalid ? d_newton : d_next;
    x = run ? next : x;
    fx = run ? f_next : fx;
    d = run ? d_next : d;
  }
  *root = x;
  *found = ok | run;
}

// FreeTimeLocalMinima of four problems: the common path in lanes, the rest
// (precondition failures, k2 = k3 = 0, a first guess left of f's minimum,
// no candidate at all) through the scalar function.
void FourLocalMinima(double w, const double* k1, const double* k2, const double* k3,
                     FreeTimeCandidates* out) {
  const Lanes zero{};
  const Lanes W{w, w, w, w}, K1{k1[0], k1[1], k1[2], k1[3]}, K2{k2[0], k2[1], k2[2], k2[3]},
              K3{k3[0], k3[1], k3[2], k3[3]};
  // x - x == 0 exactly when x is finite.
  const Mask easy = (W > zero) & (K1 >= zero) & (K3 >= zero) & (K1 - K1 == zero) &
                    (K2 - K2 == zero) & (K3 - K3 == zero) & (W - W == zero) &
                    ~((K3 == zero) & (K2 == zero));
  Lanes ti{}, guess{};
  for (int j = 0; j < 4; ++j) {
    if (!easy[j]) continue;
    ti[j] = std::sqrt(k1[j] / (6.0 * w));
    guess[j] = std::sqrt((k1[j] + std::sqrt(k1[j] * k1[j] + 12.0 * w * k3[j])) / (2.0 * w));
  }
  const QuarticOf<Lanes> q{W, K1, K2, K3};
  const Mask monotone = q.DF(ti) >= zero;
  const Lanes f_ti = q.F(ti);
  const Mask want_low = easy & (-2.0 * K2 > zero) & (~monotone | (f_ti >= zero));
  const Mask want_high = easy & (~monotone | (f_ti < zero));
  Lanes r_low, r_high;
  Mask have_low, have_high;
  NewtonFromLeftLanes(q, ti, want_low, &r_low, &have_low);
  RootConvexLanes(q, guess, ti, want_high, &r_high, &have_high);
  for (int j = 0; j < 4; ++j) {
    const bool low = have_low[j] != 0, high = have_high[j] != 0;
    if (!easy[j] || (want_high[j] && !high) || !(low || high)) {
      out[j] = FreeTimeLocalMinima(w, k1[j], k2[j], k3[j]);
      continue;
    }
    FreeTimeCandidates c;
    if (low) c.time[c.count++] = r_low[j];
    if (high && !(low && r_high[j] == r_low[j])) c.time[c.count++] = r_high[j];
    out[j] = c;
  }
}

}  // namespace

FreeTimeCandidates FreeTimeLocalMinima(double w, double k1, double k2, double k3) {
  KINOPLAN_CHECK(w > 0.0 && k1 >= 0.0 && k3 >= 0.0 && std::isfinite(w) &&
                 std::isfinite(k1) && std::isfinite(k2) && std::isfinite(k3))
      << "w=" << w << " k1=" << k1 << " k2=" << k2 << " k3=" << k3;
  FreeTimeCandidates out;
  if (k3 == 0.0 && k2 == 0.0) {
    // J = w T + k1 / T.
    out.time[0] = std::sqrt(k1 / w);
    out.count = 1;
    return out;
  }
  const Quartic q{w, k1, k2, k3};
  // Inflection of f: concave on [0, ti], convex beyond.
  const double ti = std::sqrt(k1 / (6.0 * w));
  // f' at the inflection is the least slope on [0, inf) (f' falls then rises).
  // When it is >= 0, f increases everywhere: a single root.
  const double min_slope = q.DF(ti);
  const bool monotone = min_slope >= 0.0;
  const double f_ti = q.F(ti);

  double r_low = 0.0, r_high = 0.0;
  bool have_low = false, have_high = false;
  // The root in the concave part (the smallest root when there is one).
  if (-2.0 * k2 > 0.0 && (!monotone || f_ti >= 0.0)) {
    have_low = NewtonFromLeft(q, 0.0, ti, &r_low);
  }
  // The largest root, in the convex part. First guess: the root without the
  // k2 term, w T^4 = k1 T^2 + 3 k3 (exact when k2 = 0), which is >= ti.
  if (!monotone || f_ti < 0.0) {
    const double guess = std::sqrt((k1 + std::sqrt(k1 * k1 + 12.0 * w * k3)) / (2.0 * w));
    if (!RootConvex(q, guess, ti, &r_high)) {
      // The guess is left of the minimum of f: start above every root
      // instead. f(T) > 0 as soon as each of k1 T^2, 2|k2| T, 3 k3 is below
      // w T^4 / 3 (and then f'(T) > 0 too).
      double upper = std::max(std::sqrt(3.0 * k1 / w), std::sqrt(std::sqrt(9.0 * k3 / w)));
      upper = std::max(upper, std::cbrt(6.0 * std::abs(k2) / w)) * (1.0 + 1e-12);
      have_high = RootConvex(q, upper, ti, &r_high);
    } else {
      have_high = true;
    }
  }
  if (have_low) out.time[out.count++] = r_low;
  if (have_high && !(have_low && r_high == r_low)) out.time[out.count++] = r_high;
  if (out.count == 0) {
    // Rounding defeated both runs (e.g. a root at the inflection itself).
    double upper = std::max(std::sqrt(3.0 * k1 / w), std::sqrt(std::sqrt(9.0 * k3 / w)));
    upper = std::max(upper, std::cbrt(6.0 * std::abs(k2) / w)) * (1.0 + 1e-12);
    out.time[out.count++] = Bisect(q, 0.0, upper);
  }
  return out;
}

void FreeTimeLocalMinimaBatch(double w, absl::Span<const double> k1,
                              absl::Span<const double> k2, absl::Span<const double> k3,
                              absl::Span<FreeTimeCandidates> out) {
  const std::size_t n = out.size();
  KINOPLAN_CHECK(k1.size() == n && k2.size() == n && k3.size() == n)
      << k1.size() << ", " << k2.size() << ", " << k3.size() << " coefficients for " << n;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) FourLocalMinima(w, &k1[i], &k2[i], &k3[i], &out[i]);
  if (i == n) return;
  // The last 1-3 problems, padded with copies of the last one.
  double a[4], b[4], c[4];
  FreeTimeCandidates tail[4];
  for (std::size_t j = 0; j < 4; ++j) {
    const std::size_t from = std::min(i + j, n - 1);
    a[j] = k1[from];
    b[j] = k2[from];
    c[j] = k3[from];
  }
  FourLocalMinima(w, a, b, c, tail);
  for (std::size_t j = 0; i + j < n; ++j) out[i + j] = tail[j];
}

}  // namespace kinoplan::di
