// The clearance of one inflated obstacle as a collocation path constraint
// (steering/ipopt_collocation.h), for the trajectory refinement.
//
//   ObstacleClearance c(car, obstacle, /*margin=*/0.03, /*intervals=*/N,
//                       /*chord_margin=*/true, imposed);     // imposed[point]
//   problem.path_constraints.push_back(&c);
//
// At every imposed collocation point, with p the point's position,
//   d(p) >= M,   d = the obstacle's signed distance (inflated_obstacle.h),
//   M = sqrt((r + m)^2 + s^2 / 4) - r,   s = |dp/dt| tf / (2N):
// m the margin, r the obstacle's arc radius (a disc's radius, a rounded
// box's inflation), s the distance to the neighbouring collocation points
// (they are tf / 2N apart in time) estimated from the point's own speed
// dp/dt = the position rows of f(x, u). Between two points s apart, both r +
// M from the centre of an arc of radius r, the chord keeps r + m from it:
// the margin holds on the straight line between the points, not only at
// them. Without the chord margin M = m.
//
// Why a function of the point's variables (and tf): the constraint is one
// fixed smooth function of the decision variables, so the NLP is the same
// whatever trajectory it starts from, and its solution is a fixed point of
// the refinement (a margin computed from the starting trajectory's spacing
// changes from one refinement to the next and needs rounds that need not
// settle).
//
// Smoothness: a disc's d is smooth away from its centre; a rounded box's is
// C^1 outside the box with a piecewise Hessian (face and corner regions) and
// only continuous inside it. The refinement starts from a collision-free
// trajectory and keeps every point outside by M, so the solver works where
// d is C^1. Derivatives are exact (first and second), with the system's
// Jacobians and second derivatives (has_second_derivatives() required).
#ifndef KINOPLAN_STEERING_OBSTACLE_CLEARANCE_H_
#define KINOPLAN_STEERING_OBSTACLE_CLEARANCE_H_

#include <vector>

#include "collision/inflated_obstacle.h"
#include "dynamics/system.h"
#include "steering/ipopt_collocation.h"

namespace kinoplan {

class ObstacleClearance final : public PathConstraint {
 public:
  // `imposed[point]` for the mesh's 2N + 1 points. `system` and `obstacle`
  // must outlive the constraint.
  ObstacleClearance(const System& system, const InflatedObstacle& obstacle, double margin,
                    int intervals, bool chord_margin, std::vector<char> imposed);

  int num_rows() const override { return 1; }
  // Every (x, u) entry and tf (index n + m).
  const std::vector<int>& variables() const override { return vars_; }
  bool ImposedAt(int point, int) const override { return imposed_[point] != 0; }
  void Bounds(int, double* lower, double* upper) const override;
  void Evaluate(int, const double* v, double* g) const override;
  void Jacobian(int, const double* v, double* jacobian) const override;
  void WeightedHessian(int, const double* v, const double* w, double* hessian) const override;

  // M at a point with position speed `speed` [m/s] and final time tf.
  double Margin(double speed, double tf) const;

  // From now on d is linearised at `where[point]` for each imposed point:
  // d(p0) + n(p0) . (p - p0), the separating half-plane of p0 (conservative:
  // d is convex outside the obstacle, inflated_obstacle.h). It keeps each
  // point on its side of the obstacle (the homotopy class of the positions
  // `where`); the refinement's fallback re-linearises it in rounds.
  void LinearizeAt(const std::vector<Eigen::Vector2d>& where);

 private:
  struct Terms;
  Terms Compute(int point, const double* v, bool second) const;
  void ChordMarginTerms(const StateVector& x, const ControlVector& u, double tf, bool second,
                        Terms* margin) const;

  const System& system_;
  const InflatedObstacle& obstacle_;
  double margin_;
  int intervals_;
  bool chord_;
  std::vector<char> imposed_;
  std::vector<int> vars_;
  std::vector<Eigen::Vector2d> at_;         // linearisation points (empty: exact)
  std::vector<DistanceDerivatives> linear_;  // d and n there
};

}  // namespace kinoplan

#endif  // KINOPLAN_STEERING_OBSTACLE_CLEARANCE_H_
