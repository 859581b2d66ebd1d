// Validity of a steered edge: collision-free and within the system's bounds.
//
//   EdgeChecker edges(system, checker, /*resolution_s=*/0.01);
//   if (edges.Valid(edge.trajectory)) { ... }
//
// Collision: the edge's position curve is replaced by a polyline through
// points at most `resolution_s` apart in time, tested with
// CollisionChecker::PathFree (exact segment geometry). Between two samples
// (t0, x0, u0), (t1, x1, u1) of the trajectory the positions are the cubic
// Hermite interpolant of the sample positions and their time derivatives
// (the position rows of f(x0, u0) and f(x1, u1)), evaluated at
// ceil((t1 - t0) / resolution_s) equal steps:
//  - for the double integrator (control linear in t => position cubic in t)
//    the interpolant IS the trajectory, so these are exact points on it;
//  - for a smooth system its error is O(h^4) (h = sample spacing; about 1e-8
//    for the car at 0.05 s).
// The independent solution check (solution_check.h) re-simulates the plan
// with RK4 and tests the polyline of points at the same times; those agree
// with these to about 1e-6 (it enforces that much at the samples), so a
// planner checker built with a margin of 1e-4 (CollisionChecker's `margin`)
// can never accept an edge that the check then finds in collision. With
// resolution_s = 0 the polyline is the edge's own samples (for measuring
// what densification buys; not for production use).
//
// Bounds: every sample's state and control within System::bounds() (1e-9).
// Scratch buffers are reused: one instance per thread.
#ifndef KINOPLAN_PLANNING_EDGE_CHECKER_H_
#define KINOPLAN_PLANNING_EDGE_CHECKER_H_

#include <vector>

#include <Eigen/Core>

#include "collision/collision_checker.h"
#include "dynamics/system.h"
#include "dynamics/trajectory.h"

namespace kinoplan {

enum class EdgeVerdict { kValid, kCollision, kOutOfBounds };

class EdgeChecker {
 public:
  EdgeChecker(const System& system, const CollisionChecker& checker, double resolution_s);

  EdgeVerdict Check(const Trajectory& edge);
  bool Valid(const Trajectory& edge) { return Check(edge) == EdgeVerdict::kValid; }

  // The polyline the last Check() tested (for tests).
  const std::vector<Eigen::Vector2d>& last_polyline() const { return points_; }

 private:
  const System& system_;
  const CollisionChecker& checker_;
  double resolution_s_;
  std::vector<Eigen::Vector2d> points_;
};

// Appends to `out` the densified positions of `traj` as described above
// (first sample included, then every step of every interval).
void DensifyPositions(const System& system, const Trajectory& traj, double resolution_s,
                      std::vector<Eigen::Vector2d>* out);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_EDGE_CHECKER_H_
