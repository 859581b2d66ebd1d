// Golden-section search and Brent's method for the minimum of a unimodal
// function on an interval.
//
//   double t = GoldenSectionMinimize([](double s) { return (s - 1) * (s - 1); },
//                                    0.0, 3.0, /*abs_tol=*/1e-9, /*rel_tol=*/0.0,
//                                    /*max_iterations=*/100);   // t ~= 1
//   double f_min;
//   double u = BrentMinimize([](double s) { return (s - 1) * (s - 1); }, 0.0, 3.0,
//                            /*abs_tol=*/1e-9, /*max_evaluations=*/100, &f_min);
//
// ## GoldenSectionMinimize
// Keeps a bracket [lo, hi] and two interior points at the golden ratio; each
// iteration drops the side of the larger value and costs one evaluation of f.
// Stops after `max_iterations` or once hi - lo <= abs_tol + rel_tol * hi, and
// returns the midpoint of the final bracket.
//
// ## BrentMinimize
// Brent's method (R. P. Brent, "Algorithms for Minimization without
// Derivatives", 1973, ch. 5, procedure localmin): golden-section steps,
// replaced by the minimum of the parabola through the three best points so
// far whenever that step is inside the bracket and shrinks fast enough. On a
// smooth minimum it converges superlinearly (6-12 evaluations where the
// golden section needs 31 to bracket the minimiser to 1e-6 of the interval,
// base/golden_section_test);
// on a kink or a minimum at an end it falls back to golden steps. Stops once
// the bracket around the best point x is within abs_tol / 2 + 3e-8 |x| on
// either side (so the minimiser is within that of the returned point), or
// after `max_evaluations` evaluations of f. Returns the best point evaluated
// (never an end of [lo, hi]); `f_min` (optional) gets its value.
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

template <class F>
double BrentMinimize(const F& f, double lo, double hi, double abs_tol, int max_evaluations,
                     double* f_min = nullptr) {
  const double c = 0.5 * (3.0 - std::sqrt(5.0));  // the golden section's smaller part
  const double rel = 1.5e-8;                        // sqrt of double's epsilon
  double a = lo, b = hi;
  // x: the least value so far, w: the second least, v: the previous w.
  double x = a + c * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;  // this step and the one before the last
  for (int evaluations = 1; evaluations < max_evaluations; ++evaluations) {
    const double m = 0.5 * (a + b);
    const double tol = rel * std::abs(x) + 0.25 * abs_tol, tol2 = 2.0 * tol;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;  // x - a and b - x both <= tol2
    double p = 0.0, q = 0.0, r = 0.0;
    if (std::abs(e) > tol) {  // the parabola through x, w, v: its vertex is x + p / q
      r = (x - w) * (fx - fv);
      q = (x - v) * (fx - fw);
      p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) {
        p = -p;
      } else {
        q = -q;
      }
      r = e;
      e = d;
    }
    if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
      d = p / q;  // parabolic step: inside the bracket, less than half the step before last
      const double u = x + d;
      if (u - a < tol2 || b - u < tol2) d = x < m ? tol : -tol;
    } else {
      e = (x < m ? b : a) - x;  // golden-section step into the larger part
      d = c * e;
    }
    const double u = x + (std::abs(d) >= tol ? d : (d > 0.0 ? tol : -tol));
    const double fu = f(u);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
  if (f_min != nullptr) *f_min = fx;
  return x;
}

}  // namespace kinoplan

#endif  // KINOPLAN_BASE_GOLDEN_SECTION_H_
