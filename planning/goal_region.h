// Where the planners aim for the goal.
//
//   std::optional<Eigen::Vector2d> g = GoalTarget(problem);
//   if (!g) { /* the whole goal disc is in collision: no solution */ }
//
// A solution must end within goal_tolerance of goal_position (closed disc).
// The goal position itself may be in collision while part of the disc is
// free (the shipped di_walls has its goal 0.086 inside an obstacle's
// boundary), so the planners aim for:
//  - goal_position when it is free;
//  - else the free point of the disc (shrunk by 1%) with the largest
//    clearance, from a deterministic 61 x 61 grid over the disc;
//  - nullopt when no grid point is free.
// With a full goal state the target is the goal state's own position (it is
// then required to be free).
#ifndef KINOPLAN_PLANNING_GOAL_REGION_H_
#define KINOPLAN_PLANNING_GOAL_REGION_H_

#include <optional>

#include <Eigen/Core>

#include "planning/problem.h"

namespace kinoplan {

std::optional<Eigen::Vector2d> GoalTarget(const PlanningProblem& problem);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_GOAL_REGION_H_
