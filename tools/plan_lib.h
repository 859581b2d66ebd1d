// What //tools:plan, //tools:compare and the thin planner binaries share (no
// flags here: tools/plan_main.cc reads them).
//
//   PlanRequest req;  req.planner = "fmt_pff";  req.config.samples = 1000;
//   absl::StatusOr<std::unique_ptr<PlanningSetup>> setup = MakeToolSetup(scenario, "");
//   absl::StatusOr<std::unique_ptr<Planner>> planner = MakePlanner(req);
//   PlannerResult r = (*planner)->Solve((*setup)->problem(), req.MakeTermination());
//   nlohmann::json j = ResultJson(req, (*setup)->scenario(), r, check_status);
//
// result.json (kinoplan.result/1): scenario, planner, seed, samples, radius,
// status, message, solved, cost, tree_size, solution {t, x, u} (the whole
// trajectory, samples <= 0.05 s apart and at every edge boundary, a control
// jump as a repeated sample), solution_check ("ok" or the failure),
// anytime [{iteration, cost}], counters {...}; from //tools:plan also
// radius_capped {requested, used, by} when the radius used is a cap
// (RadiusCap below); and the only
// non-deterministic fields: planning_time_s and timing {...}. Same inputs and
// seed give the same file apart from those two (tested).
#ifndef KINOPLAN_TOOLS_PLAN_LIB_H_
#define KINOPLAN_TOOLS_PLAN_LIB_H_

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "collision/scenario.h"
#include "planning/planner.h"
#include "planning/planner_registry.h"
#include "planning/refine.h"
#include "planning/setup.h"

namespace kinoplan {

// The planners the tools offer: kinoplan's (CorePlanners()) followed by the
// OMPL bridge's (planning/ompl/ompl_planners.h: ompl_sst, ompl_rrt,
// ompl_kpiece), composed here, the one place that does.
const PlannerRegistry& ToolPlanners();

// The planning flags of the tools: a planner name of the registry
// (planning/planner_registry.h), its config and the time limit.
struct PlanRequest {
  std::string planner = "fmt_pff";  // ToolPlanners().Names()
  PlannerConfig config;             // samples, seed, radius, ... (the flags)
  double time_limit_s = std::numeric_limits<double>::infinity();
  BudgetClock clock = BudgetClock::kWall;  // of time_limit_s (compare --cpu_time)
  // Seconds between progress lines on stderr during a long Solve() (the
  // first after that long: a short run prints none); 0: none.
  double progress_s = 0.0;

  // InvalidArgument naming the flag (--planner, --samples, ...).
  absl::Status Validate() const;
  Termination MakeTermination() const;
};

// One progress line of `planner` (Termination::progress), e.g.
// "fmt_pff: expanding 12000 / 40000 (30.0 %), 41.2 s elapsed, ETA 95 s".
// The ETA is this phase's, extrapolated linearly from its rate so far, and
// never beyond the time limit; a phase without a known total has none.
std::string FormatProgress(const std::string& planner, const ProgressUpdate& update);

// Validate(), then the registry's planner; InvalidArgument for an unknown
// planner name or bad options.
absl::StatusOr<std::unique_ptr<Planner>> MakePlanner(const PlanRequest& request);

// The setup of `scenario` for a tool: `model_dir_flag` resolved with
// ResolveUserPath; empty = the shipped models (//models:car,
// FindShippedCarModels) when the scenario's system needs models.
absl::StatusOr<std::unique_ptr<PlanningSetup>> MakeToolSetup(const Scenario& scenario,
                                                             const std::string& model_dir_flag);

// A plan as the tools hand it out: the planner's result and, when
// refinement was asked for and the planner solved, the verified refinement
// of its solution (planning/refine.h: locally optimal with Ipopt, accepted
// only when it passes CheckSolution and costs no more; otherwise the
// planner's solution unchanged, with the reason).
struct PlanOutcome {
  PlannerResult result;                   // the planner's raw output
  std::optional<RefinedPlan> refinement;  // set when refinement ran
  double refine_s = 0.0;                  // wall time of the refinement(s)
  // fmt_pff refined inside Solve(): refine_s (all its refinements) is then
  // already part of result.stats.total_s.
  bool refined_in_planner = false;

  // The trajectory handed to the user and its true cost: the refined one
  // when refinement was applied, else the planner's.
  const Trajectory& solution() const {
    return refinement && refinement->applied ? refinement->trajectory : result.solution;
  }
  double cost() const {
    return refinement && refinement->applied ? refinement->cost_after : result.cost;
  }
  // Planning plus refinement.
  double total_s() const { return result.stats.total_s + (refined_in_planner ? 0.0 : refine_s); }
};

// Solves `setup`'s problem with `planner`, then refines the solution when
// `refine` (and the planner solved). A planner made with
// PlannerConfig::refine_checker = &setup.exact_checker() that refines its
// improvements itself (fmt_pff: every new best solution of its anytime
// batches) reports its best refinement in PlannerResult::refinement: that
// one is the outcome's, nothing is refined twice; result.solution stays the
// planner's tree path. InvalidArgument only for a refinement
// input the planner should never produce (a bug: the tools report it).
// The refinement after the planner gets `refine_time_limit_s` of wall time
// (RefineOptions::time_limit_s).
absl::StatusOr<PlanOutcome> PlanAndRefine(
    const PlanningSetup& setup, Planner& planner, const Termination& termination, bool refine,
    double refine_time_limit_s = std::numeric_limits<double>::infinity());

// One plan as //tools:plan makes it (the Python module makes the same): the
// setup of `scenario` (MakeToolSetup with `model_dir_flag`), the planner of
// `request` (with `refine`, planners that refine each new best do so
// against the exact checker), PlanAndRefine, the independent check of what
// the user gets, and its result.json (ResultJson, plus "radius_capped" when
// a cap applied: RadiusCap).
struct PlanRun {
  std::unique_ptr<PlanningSetup> setup;
  PlanOutcome outcome;
  absl::Status check;     // CheckSolution of outcome.solution(); OK when not solved
  nlohmann::json result;  // result.json
};
// InvalidArgument for bad input (the request, the setup, a scenario the
// planner refuses: the message names it); Internal for what should never
// happen (a refinement input the planner produced wrongly).
absl::StatusOr<PlanRun> RunPlan(PlanRequest request, const Scenario& scenario,
                                const std::string& model_dir_flag, bool refine);

nlohmann::json TrajectoryJson(const Trajectory& traj);
// result.json of one plan: `cost` and `solution` are the final ones
// (PlanOutcome::cost / solution); `refinement` says what refinement did
// ({"applied": false, "status": "off"} when not asked), and `raw_solution`
// holds the planner's own solution when the refined one replaced it.
nlohmann::json ResultJson(const PlanRequest& request, const Scenario& scenario,
                          const PlanOutcome& outcome, const absl::Status& check);

// The keys of ResultJson holding timings (removed to compare two runs), and
// the timing inside "refinement".
inline constexpr const char* kTimingKeys[] = {"planning_time_s", "timing"};
inline constexpr const char* kRefinementTimingKey = "time_s";

// `path` resolved against $BUILD_WORKING_DIRECTORY when relative and set
// (bazel run runs tools inside the runfiles tree).
std::string ResolveUserPath(const std::string& path);

// When the radius a planner used (`used`, PlannerResult::radius) is a cap
// and not what was asked: config.radius > used, or config.radius = 0 (the
// FMT* rule) and used equals a cap. Returns {"requested": config.radius or
// null for the rule, "used", "by": "learned steering's training range
// (problem.max_radius)" or "--max_radius"}; nullopt when nothing was capped.
std::optional<nlohmann::json> RadiusCap(const PlannerConfig& config, double problem_max_radius,
                                        double used);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_PLAN_LIB_H_
