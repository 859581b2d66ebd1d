#include "steering/double_integrator_free_time.h"

#include <algorithm>
#include <cmath>

#include "base/check.h"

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

struct Quartic {
  double w, k1, k2, k3;
  // f(T) = w T^4 - k1 T^2 - 2 k2 T - 3 k3 = T^4 dJ/dT.
  double F(double T) const { return ((w * T * T - k1) * T - 2.0 * k2) * T - 3.0 * k3; }
  // f'(T) = 4 w T^3 - 2 k1 T - 2 k2.
  double DF(double T) const { return (4.0 * w * T * T - 2.0 * k1) * T - 2.0 * k2; }
  // f''(T) = 12 w T^2 - 2 k1.
  double D2F(double T) const { return 12.0 * w * T * T - 2.0 * k1; }
};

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

}  // namespace kinoplan::di
