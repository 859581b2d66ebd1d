// The planners by name. A registry is a VALUE: the core's planners
// (CorePlanners(), this library) and, for the tools, the OMPL bridge's
// (planning/ompl/ompl_planners.h OmplPlannerEntries()) composed by the
// caller with With(); nothing registers itself, nothing here knows OMPL.
// Tools (flags, help, errors), tests and Python build planners from one.
//
//   const PlannerRegistry& core = CorePlanners();     // fmt_pff, fmt_pff_paper, fmt, kino_rrt_star
//   PlannerRegistry all = core.With(OmplPlannerEntries());  // + ompl_sst, ompl_rrt, ompl_kpiece
//   PlannerConfig c;  c.samples = 1000;  c.seed = 1;
//   absl::StatusOr<std::unique_ptr<Planner>> p = all.Make("fmt_pff", c);
//   if (!p.ok()) { std::cerr << p.status().message(); return 2; }  // unknown name, bad option
//   PlannerResult r = (*p)->Solve(setup->problem(), Termination{});
//   for (const std::string& name : all.Applicable(setup->problem())) { ... }
//
// Each entry (the core's: planning/planner_registry.cc, kPlanners) has the
// name (equal to the planner's Planner::name()), a one-line description,
// whether the planner is anytime, what `samples` counts for it, and a
// factory from the generic PlannerConfig to the planner's own options.
// Adding a planner is adding an entry. The config is validated by the
// planner's options (their Validate(), e.g. "fmt_star.num_samples: must be
// >= 1"), not a second time here.
#ifndef KINOPLAN_PLANNING_PLANNER_REGISTRY_H_
#define KINOPLAN_PLANNING_PLANNER_REGISTRY_H_

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "collision/collision_checker.h"
#include "planning/planner.h"
#include "planning/problem.h"

namespace kinoplan {

// What every planner takes, whatever its own options call it (defaults are
// the planners' defaults).
struct PlannerConfig {
  int samples = 1000;   // FMT* family: n samples; Kino-RRT*: iterations
  uint64_t seed = 1;    // of the run's random generator
  double radius = 0.0;  // connection radius; 0 = the planner's default rule
  // Inexact (e.g. learned) edges must end this close to their target.
  double steer_tolerance = 0.3;
  double max_radius = std::numeric_limits<double>::infinity();  // cap on the radius
  // Time step of the densified collision polyline (planning/edge_checker.h).
  double collision_resolution_s = 0.01;
  // When set, a planner that can refine each new best solution itself
  // (fmt_pff: FmtPffOptions::refine, planning/refine.h) does so against this
  // checker (the exact one, margin 0) and reports the best refinement in
  // PlannerResult::refinement; other planners ignore it. Must outlive Solve().
  const CollisionChecker* refine_checker = nullptr;
  // Wall-clock budget of each refinement (RefineOptions::time_limit_s).
  double refine_time_limit_s = std::numeric_limits<double>::infinity();
};

// The memory budget of one planner run (README "Reliability"; issue 10).
// A run keeps, per sample (Kino-RRT*: per iteration that adds a node), the
// sample, its tree node with its edge trajectory, and its cached
// neighbourhood, whose size grows like log n. Measured peak resident memory
// (`plan --refine=false` on di_forest, /usr/bin/time): fmt_pff 11 MB at
// n = 300, 92 MB at n = 10,000, 764 MB at n = 40,000 (18.8 KB per sample);
// fmt_pff_paper 36 / 103 MB at 10,000 / 40,000 (2.3 KB per sample), fmt
// 108 / 416 MB (10 KB), kino_rrt_star 35 / 90 MB (2.2 KB); car_forest
// fmt_pff 145 MB at 10,000 (13 KB).
// Estimate: kPlannerBytesPerSample = 24 KiB (the heaviest planner, with
// room for the log n growth); budget 4 GiB; so at most kMaxPlannerSamples
// = 160,000 samples or iterations (3.75 GiB), refused beyond. Before,
// `--samples=100000000` ran on with no word towards ~2.4 TB until killed.
inline constexpr int64_t kPlannerMemoryBudgetBytes = int64_t{4} << 30;
inline constexpr int64_t kPlannerBytesPerSample = 24 << 10;
inline constexpr int kMaxPlannerSamples = 160000;
static_assert(kMaxPlannerSamples * kPlannerBytesPerSample <= kPlannerMemoryBudgetBytes);

// OK when `samples` (a sample count or Kino-RRT* iteration count) is within
// the budget; otherwise InvalidArgument "<samples> would need about <X> GB,
// more than the 4 GiB memory budget of a run at ~24 KB per sample, README
// \"Reliability\": at most 160000", for the caller to prefix with its field.
absl::Status CheckSampleBudget(int64_t samples);
// The same text, for a flag parser's range (tools/flag_values.h IntRange).
std::string SampleBudgetNote();

struct PlannerEntry {
  const char* name;         // Planner::name() of what `make` returns
  const char* description;  // one line, for help texts
  // Anytime: every improvement is logged (PlannerResult::anytime), so one
  // run under a time limit gives the cost-vs-time curve (Kino-RRT*:
  // `samples` are iterations; fmt_pff: the first batch, doubling while time
  // remains; OMPL's: iterations without a time limit); otherwise one run per
  // sample count does.
  bool anytime;
  // The planner's options from the config, validated by them.
  absl::StatusOr<std::unique_ptr<Planner>> (*make)(const PlannerConfig& config);
  // PlannerConfig::samples is an iteration budget (Kino-RRT*, OMPL's
  // planners), not a sample count (the FMT* family).
  bool samples_are_iterations = false;
  // Honours PlannerConfig::refine_checker: refines each new best solution
  // itself, inside Solve() (fmt_pff).
  bool refines_itself = false;
};

class PlannerRegistry {
 public:
  // Names must be unique (checked).
  explicit PlannerRegistry(std::vector<PlannerEntry> entries);

  // This registry's entries followed by `more` (names unique, checked).
  PlannerRegistry With(const std::vector<PlannerEntry>& more) const;

  // In registry order (the order of help texts and lists).
  const std::vector<PlannerEntry>& entries() const { return entries_; }
  std::vector<std::string> Names() const;
  // "fmt_pff, fmt_pff_paper, fmt or kino_rrt_star": the names as a sentence.
  std::string NameList() const;
  // nullptr for an unknown name.
  const PlannerEntry* Find(absl::string_view name) const;
  // OK for a known name, else InvalidArgument
  // `unknown planner "X" (fmt_pff, fmt_pff_paper, fmt or kino_rrt_star)`.
  absl::Status CheckName(absl::string_view name) const;
  // CheckName's InvalidArgument for an unknown name; the options'
  // InvalidArgument for a bad config. config.samples beyond
  // kMaxPlannerSamples is refused ("samples: ...").
  absl::StatusOr<std::unique_ptr<Planner>> Make(absl::string_view name,
                                                const PlannerConfig& config) const;
  // The planners (in registry order) whose CheckApplicable(problem) is OK
  // with `config`: e.g. only those that need no full-state TPBVP for a
  // PFF-only steering. Empty when the problem itself is invalid.
  std::vector<std::string> Applicable(const PlanningProblem& problem,
                                      const PlannerConfig& config = {}) const;

 private:
  std::vector<PlannerEntry> entries_;
};

// kinoplan's own planners: fmt_pff, fmt_pff_paper, fmt, kino_rrt_star (a
// constant table).
const PlannerRegistry& CorePlanners();

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_PLANNER_REGISTRY_H_
