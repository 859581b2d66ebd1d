// A compass search over a 2-D vector (a velocity), shared by the tree
// improvers (exact_rewire.h's through states, velocity_descent.h):
//
//   double best = cost_at_v;
//   best = CompassSearch2D(/*initial_step=*/0.5, /*min_step=*/0.05, /*max_iterations=*/40,
//                          best, &v, [&](const CompassCandidates& w, CompassCosts* c) { ... });
//
// Each iteration evaluates the 8 points v + step * d (d: the 4 axis and the
// 4 diagonal unit directions, in that fixed order) in one call; the cheapest
// (the first on ties) becomes v when it is strictly below the best so far
// and the step doubles, else the step is quartered. Stops after
// max_iterations or once step <= min_step. Returns the best cost (v holds
// its point). Candidates whose cost is +inf (infeasible) never win.
#ifndef KINOPLAN_PLANNING_COMPASS_SEARCH_H_
#define KINOPLAN_PLANNING_COMPASS_SEARCH_H_

#include <cmath>

#include <Eigen/Core>

namespace kinoplan {

using CompassCandidates = Eigen::Matrix<double, 2, 8>;
using CompassCosts = Eigen::Matrix<double, 8, 1>;

inline const CompassCandidates& CompassDirections() {
  static const CompassCandidates kDirs =
      (CompassCandidates() << 1, -1, 0, 0, M_SQRT1_2, -M_SQRT1_2, M_SQRT1_2, -M_SQRT1_2, 0, 0,
       1, -1, M_SQRT1_2, M_SQRT1_2, -M_SQRT1_2, -M_SQRT1_2)
          .finished();
  return kDirs;
}

// costs(candidates, &c): c[k] = the cost at candidates.col(k).
template <typename Costs>
double CompassSearch2D(double initial_step, double min_step, int max_iterations, double best,
                       Eigen::Vector2d* v, Costs&& costs) {
  double step = initial_step;
  CompassCandidates w;
  CompassCosts c;
  for (int it = 0; it < max_iterations && step > min_step; ++it) {
    w = (step * CompassDirections()).colwise() + *v;
    costs(w, &c);
    int arg = 0;
    for (int k = 1; k < 8; ++k) {
      if (c[k] < c[arg]) arg = k;
    }
    if (c[arg] < best) {
      best = c[arg];
      *v = w.col(arg);
      step *= 2.0;
    } else {
      step *= 0.25;
    }
  }
  return best;
}

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_COMPASS_SEARCH_H_
