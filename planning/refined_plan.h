// What a verified refinement (planning/refine.h's RefinePlan) hands back: a
// plain struct, in its own header so that PlannerResult can carry the
// refinement a planner ran inside Solve() (planning/planner.h) without
// depending on the optimizer.
//
//   const RefinedPlan& f = *result.refinement;
//   use(f.trajectory, f.cost_after);   // refined (f.applied), or the plan unchanged
#ifndef KINOPLAN_PLANNING_REFINED_PLAN_H_
#define KINOPLAN_PLANNING_REFINED_PLAN_H_

#include <string>

#include "dynamics/trajectory.h"

namespace kinoplan {

struct RefinedPlan {
  bool applied = false;      // trajectory is the refined one
  std::string status;        // "refined", or why the plan was kept
  double cost_before = 0.0;  // TrajectoryCost of the plan
  double cost_after = 0.0;   // of `trajectory` (== cost_before when not applied)
  double time_s = 0.0;       // wall time of the whole call
  int intervals = 0;         // N of the accepted (else the last) attempt
  int iterations = 0;        // Ipopt iterations, all attempts and rounds
  int attempts = 0;          // refinement attempts made
  int rounds = 0;            // Ipopt solves, all attempts
  Trajectory trajectory;     // the refined trajectory, or the plan unchanged
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_REFINED_PLAN_H_
