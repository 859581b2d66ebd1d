// The OMPL bridge's registry entries: ompl_sst, ompl_rrt, ompl_kpiece
// (planning/ompl/ompl_planner.h), for a caller to compose with the core's.
//
//   PlannerRegistry planners = CorePlanners().With(OmplPlannerEntries());
//   absl::StatusOr<std::unique_ptr<Planner>> p = planners.Make("ompl_sst", config);
//
// PlannerConfig maps onto OmplPlannerOptions: seed -> seed (every RNG of
// the run, see ompl_planner.h "Determinism"), samples -> max_iterations
// (the iteration budget when there is no time limit), collision_resolution_s
// -> collision_resolution_s; radius, max_radius, steer_tolerance and
// refine_checker do not apply (no steering, no refinement inside) and are
// ignored. All three entries are anytime in the registry's sense: one run
// under a time limit gives their cost-vs-time curve (SST's improvements;
// RRT's and KPIECE1's single first solution).
#ifndef KINOPLAN_PLANNING_OMPL_OMPL_PLANNERS_H_
#define KINOPLAN_PLANNING_OMPL_OMPL_PLANNERS_H_

#include <vector>

#include "planning/planner_registry.h"

namespace kinoplan {

std::vector<PlannerEntry> OmplPlannerEntries();

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_OMPL_OMPL_PLANNERS_H_
