#include "planning/ompl/ompl_planners.h"

#include <memory>

#include "planning/ompl/ompl_planner.h"

namespace kinoplan {
namespace {

template <OmplAlgorithm kAlgorithm>
absl::StatusOr<std::unique_ptr<Planner>> MakeOmpl(const PlannerConfig& c) {
  OmplPlannerOptions o;
  o.algorithm = kAlgorithm;
  o.seed = c.seed;
  o.max_iterations = c.samples;
  o.collision_resolution_s = c.collision_resolution_s;
  if (absl::Status s = o.Validate(); !s.ok()) return s;
  return std::unique_ptr<Planner>(new OmplPlanner(o));
}

}  // namespace

std::vector<PlannerEntry> OmplPlannerEntries() {
  return {
      {"ompl_sst",
       "OMPL 1.5 control::SST (Li, Littlefield & Bekris) on RK4 propagation of the system, cost "
       "J carried as a state; anytime",
       true, &MakeOmpl<OmplAlgorithm::kSst>, /*samples_are_iterations=*/true},
      {"ompl_rrt", "OMPL 1.5 control::RRT; stops at its first solution", true,
       &MakeOmpl<OmplAlgorithm::kRrt>, /*samples_are_iterations=*/true},
      {"ompl_kpiece", "OMPL 1.5 control::KPIECE1 (position projection); stops at its first solution",
       true, &MakeOmpl<OmplAlgorithm::kKpiece>, /*samples_are_iterations=*/true},
  };
}

}  // namespace kinoplan
