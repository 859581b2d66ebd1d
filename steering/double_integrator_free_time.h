// The one-dimensional free-final-time problem shared by the double
// integrator's full TPBVP and PFF closed forms.
//
//   di::FreeTimeCandidates c = di::FreeTimeLocalMinima(w, k1, k2, k3);
//   for (int i = 0; i < c.count; ++i) J = min(J, exact_cost_at(c.time[i]));
//   di::FreeTimeLocalMinimaBatch(w, k1s, k2s, k3s, absl::MakeSpan(cands));  // n at once
//
// Both closed forms have, for a fixed arrival time T > 0, the cost
//
//   J(T) = w T + k1 / T + k2 / T^2 + k3 / T^3,   w > 0, k1 >= 0, k3 >= 0,
//
// (the last three terms are the minimum control energy, >= 0 for every T).
// dJ/dT = w - k1/T^2 - 2 k2/T^3 - 3 k3/T^4, so, multiplied by T^4 > 0, the
// stationary times are the positive roots of the quartic (no cubic term)
//
//   f(T) = w T^4 - k1 T^2 - 2 k2 T - 3 k3,     sign(dJ/dT) = sign(f).
//
// Structure used to find every local minimum without a general root solver:
//  - f(0) = -3 k3 <= 0 and f -> +inf, so J falls then rises; by Descartes'
//    rule f has 1 or 3 positive roots r1 <= r2 <= r3. J has local minima at
//    r1 and r3 (f crosses - to +) and a local maximum at r2, so the global
//    minimum is at r1 or r3.
//  - f'' = 12 w T^2 - 2 k1: f is concave on [0, Ti] and convex on [Ti, inf),
//    Ti = sqrt(k1 / (6 w)).
//  - r1, when it lies in the concave part, is the limit of Newton's method
//    started at T = 0 (f concave and increasing up to r1: the iterates rise
//    monotonically and never overshoot). Otherwise f < 0 on [0, Ti] and the
//    only root lies in the convex part.
//  - r3, when it lies in the convex part, is found from any point x >= Ti
//    with f'(x) > 0 (such a point lies on the increasing branch, right of
//    f's minimum): a Newton step from there lands right of r3 (tangents of a
//    convex function lie below it) and the iterates then fall monotonically.
//    We take Halley steps (cubic convergence) when they stay on that branch
//    and Newton steps otherwise, from the first guess sqrt of the root of
//    w T^4 = k1 T^2 + 3 k3 (f without its k2 term; >= Ti, within ~30% of r3
//    in typical planning queries, exact when k2 = 0), or, when that guess
//    is left of f's minimum, from an upper bound on every root. When no
//    root lies in the convex part, every root lies in the concave part,
//    where a concave f has at most two roots, so there is just r1.
//  - Whether to look at all: f'(Ti) is the least slope of f on T > 0; when
//    it is >= 0, f is increasing and f(Ti) says which part holds the root.
// Each run stops when it leaves its region (no root there) or converges (a
// relative step below 1e-6 for Halley, 1e-9 for Newton: the error after it
// is ~1e-18); a bisection on [0, bound] is the safety net should both fail
// to rounding. About 3 polynomial evaluations per call in practice.
// The caller evaluates its own (cancellation-free) J at the candidates: the
// k-form above is only used for the roots.
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_FREE_TIME_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_FREE_TIME_H_

#include "absl/types/span.h"

namespace kinoplan::di {

// The closed forms solve a rescaled problem when max(k1, |k2|, k3) exceeds
// this, so that no power of T in f overflows (for w within 1e+-100).
inline constexpr double kRescaleAbove = 1e100;

// The local minimisers of J on T > 0 (one or two, ascending).
struct FreeTimeCandidates {
  double time[2] = {0.0, 0.0};
  int count = 0;
};

// Local minimisers of J(T) = w T + k1/T + k2/T^2 + k3/T^3 on T > 0.
// Requires w > 0, k1 >= 0, k3 >= 0, all finite (checked). When k2 = k3 = 0
// the single minimiser is sqrt(k1 / w) (0 when k1 = 0 as well: J = w T).
FreeTimeCandidates FreeTimeLocalMinima(double w, double k1, double k2, double k3);

// out[i] = FreeTimeLocalMinima(w, k1[i], k2[i], k3[i]) for every i, bit for
// bit, with the root searches in SIMD lanes: the problems that need each of
// the two searches are packed eight to a vector, each lane runs the same
// operations in the same order as the scalar (a finished lane masked while
// the others iterate), and the rare paths (e.g. a first guess left of f's
// minimum, the bisection) go through the scalar function. All four spans
// have the same size (checked). For the planners' candidate sets: FMT*'s
// parent search ranks 10-50 candidates per target.
void FreeTimeLocalMinimaBatch(double w, absl::Span<const double> k1,
                              absl::Span<const double> k2, absl::Span<const double> k3,
                              absl::Span<FreeTimeCandidates> out);

}  // namespace kinoplan::di

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_FREE_TIME_H_
