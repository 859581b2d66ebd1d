// The FMT* connection radius (Janson, Schmerling, Clark, Pavone, "Fast
// marching tree", IJRR 2015, Theorem 4.1):
//
//   r_n = (1 + eta) * 2 * (1/d)^(1/d) * (mu(X_free) / zeta_d)^(1/d) * (log n / n)^(1/d)
//
// d: dimension of the space the neighbourhoods live in; n: number of
// samples; mu(X_free): Lebesgue measure of the free space; zeta_d: volume of
// the unit d-ball, pi^(d/2) / Gamma(d/2 + 1); eta > 0 (asymptotic optimality
// holds for any eta > 0).
//
//   double r = FmtConnectionRadius(/*d=*/2, /*n=*/1000, /*free_measure=*/340.0, /*eta=*/0.5);
//
// kinoplan's planners take every neighbourhood on the partial state (the
// 2-D position), for FMT*PFF, kinodynamic FMT* and Kino-RRT* alike, so their
// default uses d = 2 and mu = the free area of the workspace; the three then
// share the radius for the same n, as the paper's comparisons do.
#ifndef KINOPLAN_PLANNING_CONNECTION_RADIUS_H_
#define KINOPLAN_PLANNING_CONNECTION_RADIUS_H_

#include <cmath>

#include "base/check.h"

namespace kinoplan {

// Volume of the unit ball in R^d.
inline double UnitBallVolume(int d) {
  return std::pow(M_PI, 0.5 * d) / std::tgamma(0.5 * d + 1.0);
}

// r_n above; n >= 2 (log 1 = 0 would give r = 0).
inline double FmtConnectionRadius(int d, int n, double free_measure, double eta) {
  KINOPLAN_CHECK(d >= 1 && n >= 2 && free_measure > 0 && eta > 0);
  const double inv_d = 1.0 / d;
  return (1.0 + eta) * 2.0 * std::pow(inv_d, inv_d) *
         std::pow(free_measure / UnitBallVolume(d), inv_d) *
         std::pow(std::log(static_cast<double>(n)) / n, inv_d);
}

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_CONNECTION_RADIUS_H_
