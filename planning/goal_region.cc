#include "planning/goal_region.h"

namespace kinoplan {

std::optional<Eigen::Vector2d> GoalTarget(const PlanningProblem& problem) {
  const CollisionChecker& c = *problem.collision;
  if (problem.goal_state.has_value()) {
    const Eigen::Vector2d p = problem.system->Position(*problem.goal_state);
    if (c.PointFree(p)) return p;
    return std::nullopt;
  }
  const Eigen::Vector2d& g = problem.goal_position;
  if (c.PointFree(g)) return g;
  constexpr int kGrid = 61;
  const double radius = 0.99 * problem.goal_tolerance;
  std::optional<Eigen::Vector2d> best;
  double best_clearance = 0.0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const Eigen::Vector2d p =
          g + radius * Eigen::Vector2d(-1.0 + 2.0 * i / (kGrid - 1), -1.0 + 2.0 * j / (kGrid - 1));
      if ((p - g).norm() > radius || !c.PointFree(p)) continue;
      const double clearance = c.Clearance(p);
      if (clearance > best_clearance) {
        best_clearance = clearance;
        best = p;
      }
    }
  }
  return best;
}

}  // namespace kinoplan
