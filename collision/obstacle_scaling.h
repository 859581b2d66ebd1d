// The scenarios of the obstacle-scaling table (README, Performance): one
// planning problem with 10 ... 100,000 random small obstacles, for
// collision_benchmark and planner_benchmark.
//
//   Scenario s = ObstacleScalingScenario(*LoadScenario("data/scenarios/di_forest.json"), 100000);
//   // 200 x 200 m, start (10, 10), goal (190, 190), 100,000 grains
//
// `base` (di_forest) magnified 10x: workspace, start and goal positions
// x 10 (di_forest: a 200 x 200 m square, start (10, 10), goal (190, 190)),
// its obstacles replaced by `count` seeded random circles (ScatterCircles,
// seed 1) of radius 0.2-0.4 mm, none within 0.5 m of the start or the goal.
// Grains so small, in so large a square, that even 100,000 of them (2.5 per
// square metre) block a path rarely (about 0.002 crossings per metre with
// the planner's 0.1 mm margin), so the plans stay alike and the table
// measures what the number of obstacles costs the collision checks, not a
// harder problem. (In di_forest's own 20 x 20 m, 100,000 grains block 0.2
// per metre: the planner then works 3x harder for planning reasons.) Checks
// (KINOPLAN_CHECK) that ScatterCircles succeeds.
#ifndef KINOPLAN_COLLISION_OBSTACLE_SCALING_H_
#define KINOPLAN_COLLISION_OBSTACLE_SCALING_H_

#include <utility>

#include "absl/status/statusor.h"
#include "base/check.h"
#include "collision/random_scenario.h"
#include "collision/scenario.h"

namespace kinoplan {

inline Scenario ObstacleScalingScenario(Scenario base, int count) {
  constexpr double kMagnify = 10.0;
  base.workspace_min *= kMagnify;
  base.workspace_max *= kMagnify;
  base.start.head<2>() *= kMagnify;
  base.goal_position *= kMagnify;
  base.obstacles.clear();
  absl::StatusOr<Scenario> s = ScatterCircles(base, count, 2e-4, 4e-4, 0.5, /*seed=*/1);
  KINOPLAN_CHECK(s.ok()) << s.status().message();
  return *std::move(s);
}

}  // namespace kinoplan

#endif  // KINOPLAN_COLLISION_OBSTACLE_SCALING_H_
