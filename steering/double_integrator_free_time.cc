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
// Relative step below which a Newton run has converged.
constexpr double kRelStep = 1e-15;

struct Quartic {
  double w, k1, k2, k3;
  // f(T) = w T^4 - k1 T^2 - 2 k2 T - 3 k3 = T^4 dJ/dT.
  double F(double T) const { return ((w * T * T - k1) * T - 2.0 * k2) * T - 3.0 * k3; }
  // f'(T) = 4 w T^3 - 2 k1 T - 2 k2.
  double DF(double T) const { return (4.0 * w * T * T - 2.0 * k1) * T - 2.0 * k2; }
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
    if (step <= kRelStep * x) break;
  }
  *root = x;
  return true;
}

// Newton from `x` (f(x) > 0, right of every root of the convex part)
// leftwards; false when the run drops below `limit` or f stops rising (no
// root in the convex part).
bool NewtonFromRight(const Quartic& q, double x, double limit, double* root) {
  for (int it = 0; it < kMaxNewton; ++it) {
    const double fx = q.F(x);
    if (fx <= 0.0) break;
    const double d = q.DF(x);
    if (!(d > 0.0)) return false;
    const double step = fx / d;
    const double next = x - step;
    if (next < limit) return false;
    x = next;
    if (step <= kRelStep * x) break;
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
  // Upper bound on the positive roots: f(T) > 0 as soon as each of k1 T^2,
  // 2|k2| T, 3 k3 is below w T^4 / 3. cbrt only when the k2 term dominates.
  double upper = std::max(std::sqrt(3.0 * k1 / w), std::sqrt(std::sqrt(9.0 * k3 / w)));
  const double c1 = 6.0 * std::abs(k2) / w;
  if (c1 > upper * upper * upper) upper = std::cbrt(c1);
  upper *= 1.0 + 1e-12;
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
  // The largest root, in the convex part.
  if (!monotone || f_ti < 0.0) {
    have_high = NewtonFromRight(q, upper, ti, &r_high);
  }
  if (have_low) out.time[out.count++] = r_low;
  if (have_high && !(have_low && r_high == r_low)) out.time[out.count++] = r_high;
  if (out.count == 0) {
    // Rounding defeated both runs (e.g. a root at the inflection itself).
    out.time[out.count++] = Bisect(q, 0.0, upper);
  }
  return out;
}

}  // namespace kinoplan::di
