// Golden-section search for the minimum of a unimodal function.
//
//   double t = GoldenSectionMinimize([](double s) { return (s - 1) * (s - 1); },
//                                    0.0, 3.0, /*abs_tol=*/1e-9, /*rel_tol=*/0.0,
//                                    /*max_iterations=*/100);   // t ~= 1
//
// Keeps a bracket [lo, hi] and two interior points at the golden ratio; each
// iteration drops the side of the larger value and costs one evaluation of f.
// Stops after `max_iterations` or once hi - lo <= abs_tol + rel_tol * hi, and
// returns the midpoint of the final bracket.
#ifndef KINOPLAN_BASE_GOLDEN_SECTION_H_
#define KINOPLAN_BASE_GOLDEN_SECTION_H_

#include <cmath>

namespace kinoplan {

template <class F>
double GoldenSectionMinimize(const F& f, double lo, double hi, double abs_tol, double rel_tol,
                             int max_iterations) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = f(a), fb = f(b);
  for (int it = 0; it < max_iterations && hi - lo > abs_tol + rel_tol * hi; ++it) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = f(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = f(b);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace kinoplan

#endif  // KINOPLAN_BASE_GOLDEN_SECTION_H_
