// What //tools:plan, //tools:compare and the thin planner binaries share (no
// flags here: tools/plan_main.cc reads them).
//
//   PlanRequest req;  req.planner = "fmt_pff";  req.samples = 1000;  req.seed = 1;
//   absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner(req);
//   PlannerResult r = (*planner)->Solve(setup->problem, req.Termination());
//   nlohmann::json j = ResultJson(req, setup->scenario, r, check_status);
//
// result.json (kinoplan.result/1): scenario, planner, seed, samples, radius,
// status, message, solved, cost, tree_size, solution {t, x, u} (the whole
// trajectory, samples <= 0.05 s apart and at every edge boundary, a control
// jump as a repeated sample), solution_check ("ok" or the failure),
// anytime [{iteration, cost}], counters {...}; and the only
// non-deterministic fields: planning_time_s and timing {...}. Same inputs and
// seed give the same file apart from those two (tested).
#ifndef KINOPLAN_TOOLS_PLAN_LIB_H_
#define KINOPLAN_TOOLS_PLAN_LIB_H_

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "collision/scenario.h"
#include "planning/planner.h"

namespace kinoplan {

struct PlanRequest {
  std::string planner = "fmt_pff";  // fmt_pff | fmt | kino_rrt_star
  int samples = 1000;               // FMT*: n; Kino-RRT*: iterations; >= 1
  uint64_t seed = 1;
  double radius = 0.0;              // 0: the default rule
  double time_limit_s = std::numeric_limits<double>::infinity();
  double steer_tolerance = 0.3;
  double max_radius = std::numeric_limits<double>::infinity();
  // Time step of the planners' densified collision polyline (0 = the edges'
  // own samples only; for measuring what densification buys).
  double collision_resolution_s = 0.01;

  absl::Status Validate() const;
  Termination MakeTermination() const;
};

// InvalidArgument for an unknown planner name or bad options.
absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const PlanRequest& request);

nlohmann::json TrajectoryJson(const Trajectory& traj);
nlohmann::json ResultJson(const PlanRequest& request, const Scenario& scenario,
                          const PlannerResult& result, const absl::Status& check);

// The keys of ResultJson holding timings (removed to compare two runs).
inline constexpr const char* kTimingKeys[] = {"planning_time_s", "timing"};

// `path` resolved against $BUILD_WORKING_DIRECTORY when relative and set
// (bazel run runs tools inside the runfiles tree).
std::string ResolveUserPath(const std::string& path);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_PLAN_LIB_H_
