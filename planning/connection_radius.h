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
//
//   ConnectionRadiusRule rule(checker, /*fixed=*/0.0, /*eta=*/1.0, /*cap=*/max_radius,
//                             /*free_area_draws=*/20000);
//   double r = rule.Radius(n);   // the planners' radius for n samples / nodes
//
// The rule needs mu(X_free) > 0, and the Monte-Carlo estimate is 0 when no
// draw lands in free space (a narrow corridor, or very few draws). Deviation
// from the paper (which assumes mu known): the planners then use the
// one-sided 95% upper confidence bound of the free share, 1 - 0.05^(1/draws)
// (the "rule of three", about 3 / draws), times the workspace area: a radius
// at least the rule's for the true measure with 95% confidence, finite, and
// unused whenever the estimate is > 0 (every shipped scenario). Every radius
// is also capped by the workspace diagonal (no two positions are farther
// apart, so a larger radius finds nothing more).
#ifndef KINOPLAN_PLANNING_CONNECTION_RADIUS_H_
#define KINOPLAN_PLANNING_CONNECTION_RADIUS_H_

#include <cmath>
#include <optional>

#include "base/check.h"
#include "collision/collision_checker.h"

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

// The free measure the rule uses for a Monte-Carlo `estimate` (workspace
// measure * free draws / draws): the estimate when > 0, else the 95% upper
// confidence bound above (> 0 for any draws >= 1).
inline double FreeMeasureForRadius(double estimate, double workspace_measure, int draws) {
  KINOPLAN_CHECK(draws >= 1 && workspace_measure > 0 && estimate >= 0);
  if (estimate > 0) return estimate;
  return workspace_measure * (1.0 - std::pow(0.05, 1.0 / draws));
}

// The planners' radius: a fixed radius, or the rule above with d = 2 and the
// free area of the workspace (EstimateFreeArea, sampler.h); either capped by
// `cap` and by the workspace diagonal.
class ConnectionRadiusRule {
 public:
  // fixed > 0: that radius; fixed == 0: the rule with `eta`; cap > 0 (may be
  // +inf); free_area_draws >= 1 (only drawn when fixed == 0). `free_area`:
  // EstimateFreeArea(workspace, free_area_draws) when the caller has it
  // (PlanningProblem::FreeArea), so the draws are not repeated.
  ConnectionRadiusRule(const CollisionChecker& workspace, double fixed, double eta, double cap,
                       int free_area_draws, std::optional<double> free_area = std::nullopt);

  // The radius for n samples (n < 2 is taken as 2); finite and > 0.
  double Radius(int n) const;
  // mu(X_free) the rule uses (0 for a fixed radius).
  double free_measure() const { return free_measure_; }

 private:
  double fixed_, eta_, cap_;
  double free_measure_ = 0.0;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_CONNECTION_RADIUS_H_
