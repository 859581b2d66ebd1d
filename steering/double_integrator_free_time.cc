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

// ---- Many problems at once (FreeTimeLocalMinimaBatch) ----
// GCC / Clang vector extensions: kLanes doubles (two AVX registers with
// -march=native, two independent chains that hide the division latency;
// four SSE2 registers in the portable build). Each lane runs the scalar
// functions above operation for operation (a finished lane is frozen by a
// mask while the others iterate), so it rounds exactly as they do; what the
// lanes do not cover (the rare paths) goes through the scalar
// FreeTimeLocalMinima itself.
constexpr int kLanes = 8;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using Mask = decltype(Lanes{} < Lanes{});

bool Any(const Mask& m) {
  for (int j = 0; j < kLanes; ++j) {
    if (m[j]) return true;
  }
  return false;
}
Lanes Splat(double x) {
  Lanes v{};
  for (int j = 0; j < kLanes; ++j) v[j] = x;
  return v;
}
// v[j] = x[index[j]].
Lanes Gather(const double* x, const int* index) {
  Lanes v{};
  for (int j = 0; j < kLanes; ++j) v[j] = x[index[j]];
  return v;
}

// NewtonFromLeft(q, 0, limit, root) on the lanes `run`; *found: the lanes
// where it returns true.
void NewtonFromLeftLanes(const QuarticOf<Lanes>& q, const Lanes& limit, Mask run, Lanes* root,
                         Mask* found) {
  const Lanes zero{}, tol = Splat(kRelStepConverged);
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
    const Mask converged = run & (step <= tol * x);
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
  const Lanes zero{}, halley_tol = Splat(kRelStepConvergedHalley),
              newton_tol = Splat(kRelStepConverged);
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

// Up to kChunk problems. The set-up of FreeTimeLocalMinima per problem,
// then each of its two root searches on the problems that need it, packed
// into full lanes (so that lanes rarely idle), then the candidates; the
// rest (precondition failures, k2 = k3 = 0, a first guess left of f's
// minimum, no candidate at all) through the scalar function.
constexpr int kChunk = 64;

void ChunkLocalMinima(double w, const double* k1, const double* k2, const double* k3, int n,
                      FreeTimeCandidates* out) {
  // The set-up in lanes, kLanes problems at a time (the chunk padded with
  // copies of its last problem): ti, which searches each problem needs, the
  // first guess of the convex search.
  double k1p[kChunk], k2p[kChunk], k3p[kChunk];
  alignas(sizeof(Lanes)) double ti[kChunk], guess[kChunk];
  double r_low[kChunk], r_high[kChunk];
  bool easy[kChunk], want_high[kChunk], have_low[kChunk] = {}, have_high[kChunk] = {};
  int low[kChunk + kLanes], high[kChunk + kLanes], n_low = 0, n_high = 0;
  const int padded = (n + kLanes - 1) / kLanes * kLanes;
  for (int i = 0; i < padded; ++i) {
    k1p[i] = k1[std::min(i, n - 1)];
    k2p[i] = k2[std::min(i, n - 1)];
    k3p[i] = k3[std::min(i, n - 1)];
  }
  const Lanes zero{}, W = Splat(w);
  for (int b = 0; b < padded; b += kLanes) {
    Lanes K1{}, K2{}, K3{};
    for (int j = 0; j < kLanes; ++j) {
      K1[j] = k1p[b + j];
      K2[j] = k2p[b + j];
      K3[j] = k3p[b + j];
    }
    const QuarticOf<Lanes> q{W, K1, K2, K3};
    // (Lanes that are not easy compute garbage, never used.)
    Lanes t{}, g{};
    const Lanes a = K1 / (6.0 * W), c = K1 * K1 + 12.0 * W * K3;
    for (int j = 0; j < kLanes; ++j) t[j] = std::sqrt(a[j]);
    Lanes e{};
    for (int j = 0; j < kLanes; ++j) e[j] = std::sqrt(c[j]);
    const Lanes h = (K1 + e) / (2.0 * W);
    for (int j = 0; j < kLanes; ++j) g[j] = std::sqrt(h[j]);
    const Mask monotone = q.DF(t) >= zero;
    const Lanes f_ti = q.F(t);
    const Mask ok = (W > zero) & (K1 >= zero) & (K3 >= zero) & (K1 - K1 == zero) &
                    (K2 - K2 == zero) & (K3 - K3 == zero) & (W - W == zero) &
                    ~((K3 == zero) & (K2 == zero));
    const Mask low_lanes = ok & (-2.0 * K2 > zero) & (~monotone | (f_ti >= zero));
    const Mask high_lanes = ok & (~monotone | (f_ti < zero));
    for (int j = 0; j < kLanes && b + j < n; ++j) {
      const int i = b + j;
      easy[i] = ok[j] != 0;
      want_high[i] = high_lanes[j] != 0;
      ti[i] = t[j];
      guess[i] = g[j];
      if (low_lanes[j]) low[n_low++] = i;
      if (high_lanes[j]) high[n_high++] = i;
    }
  }
  // Packed runs of kLanes problems; the last run's spare lanes repeat its
  // first problem (their results are not used).
  auto run_packed = [&](int* index, int count, auto&& solve) {
    for (int b = 0; b < count; b += kLanes) {
      for (int j = count; j < b + kLanes; ++j) index[j] = index[b];
      const int* ix = index + b;
      const QuarticOf<Lanes> q{W, Gather(k1, ix), Gather(k2, ix), Gather(k3, ix)};
      solve(q, ix, std::min(kLanes, count - b));
    }
  };
  run_packed(low, n_low, [&](const QuarticOf<Lanes>& q, const int* ix, int m) {
    Lanes root;
    Mask found;
    NewtonFromLeftLanes(q, Gather(ti, ix), ~Mask{}, &root, &found);
    for (int j = 0; j < m; ++j) {
      r_low[ix[j]] = root[j];
      have_low[ix[j]] = found[j] != 0;
    }
  });
  run_packed(high, n_high, [&](const QuarticOf<Lanes>& q, const int* ix, int m) {
    Lanes root;
    Mask found;
    RootConvexLanes(q, Gather(guess, ix), Gather(ti, ix), ~Mask{}, &root, &found);
    for (int j = 0; j < m; ++j) {
      r_high[ix[j]] = root[j];
      have_high[ix[j]] = found[j] != 0;
    }
  });
  for (int i = 0; i < n; ++i) {
    if (!easy[i] || (want_high[i] && !have_high[i]) || !(have_low[i] || have_high[i])) {
      out[i] = FreeTimeLocalMinima(w, k1[i], k2[i], k3[i]);
      continue;
    }
    // Written field by field (a local copied whole stalls on store
    // forwarding): the low root first, the high one unless equal to it.
    const bool low = have_low[i];
    const bool high = have_high[i] && !(low && r_high[i] == r_low[i]);
    FreeTimeCandidates& c = out[i];
    c.time[0] = low ? r_low[i] : (high ? r_high[i] : 0.0);
    c.time[1] = low && high ? r_high[i] : 0.0;
    c.count = low + high;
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
  for (std::size_t i = 0; i < n; i += kChunk) {
    const int m = static_cast<int>(std::min<std::size_t>(kChunk, n - i));
    ChunkLocalMinima(w, &k1[i], &k2[i], &k3[i], m, &out[i]);
  }
}

}  // namespace kinoplan::di
