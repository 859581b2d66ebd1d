#include "planning/planner_registry.h"

#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"
#include "planning/fmt_pff.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"

namespace kinoplan {
namespace {

template <typename P, typename Options>
absl::StatusOr<std::unique_ptr<Planner>> Validated(const Options& o) {
  if (absl::Status s = o.Validate(); !s.ok()) return s;
  return std::unique_ptr<Planner>(new P(o));
}

// The fields every planner's options share by name.
template <typename Options>
Options WithConfig(Options o, const PlannerConfig& c) {
  o.seed = c.seed;
  o.radius = c.radius;
  o.steer_tolerance = c.steer_tolerance;
  o.max_radius = c.max_radius;
  o.collision_resolution_s = c.collision_resolution_s;
  return o;
}

absl::StatusOr<std::unique_ptr<Planner>> MakeFmt(FmtStarOptions o, const PlannerConfig& c) {
  o = WithConfig(o, c);
  o.num_samples = c.samples;
  return Validated<FmtStar>(o);
}

absl::StatusOr<std::unique_ptr<Planner>> MakeFmtPffPaper(const PlannerConfig& c) {
  return MakeFmt(FmtStarOptions::Pff(), c);
}

absl::StatusOr<std::unique_ptr<Planner>> MakeFmtPff(const PlannerConfig& c) {
  FmtPffOptions o;
  o.fmt = WithConfig(FmtStarOptions::Pff(), c);
  o.fmt.num_samples = c.samples;
  o.refine = c.refine_checker != nullptr;
  o.refine_checker = c.refine_checker;
  o.refine_options.time_limit_s = c.refine_time_limit_s;
  return Validated<FmtPff>(o);
}

absl::StatusOr<std::unique_ptr<Planner>> MakeFmtFull(const PlannerConfig& c) {
  return MakeFmt(FmtStarOptions::Full(), c);
}

absl::StatusOr<std::unique_ptr<Planner>> MakeKinoRrtStar(const PlannerConfig& c) {
  KinoRrtStarOptions o = WithConfig(KinoRrtStarOptions{}, c);
  o.max_iterations = c.samples;
  return Validated<KinoRrtStar>(o);
}

}  // namespace

const PlannerRegistry& CorePlanners() {
  static const PlannerRegistry* const core = new PlannerRegistry({
      {"fmt_pff",
       "kinoplan's FMT*PFF: Algorithm 1 + radius floor 3 m + exact TPBVP rewire of the tree "
       "(exact steering) + doubling batches under a time limit; anytime",
       true, &MakeFmtPff, /*samples_are_iterations=*/false, /*refines_itself=*/true},
      {"fmt_pff_paper",
       "FMT*PFF exactly as the paper's Algorithm 1: samples positions, connects with the PFF "
       "steering",
       false, &MakeFmtPffPaper},
      {"fmt", "kinodynamic FMT*: samples full states, connects with the full TPBVP", false,
       &MakeFmtFull},
      {"kino_rrt_star", "Kino-RRT*: PFF extension, full-TPBVP rewiring; anytime", true,
       &MakeKinoRrtStar, /*samples_are_iterations=*/true},
  });
  return *core;
}

PlannerRegistry::PlannerRegistry(std::vector<PlannerEntry> entries) : entries_(std::move(entries)) {
  std::set<std::string> names;
  for (const PlannerEntry& e : entries_) {
    KINOPLAN_CHECK(names.insert(e.name).second) << "planner \"" << e.name << "\" twice";
  }
}

PlannerRegistry PlannerRegistry::With(const std::vector<PlannerEntry>& more) const {
  std::vector<PlannerEntry> all = entries_;
  all.insert(all.end(), more.begin(), more.end());
  return PlannerRegistry(std::move(all));
}

std::vector<std::string> PlannerRegistry::Names() const {
  std::vector<std::string> names;
  for (const PlannerEntry& e : entries_) names.push_back(e.name);
  return names;
}

std::string PlannerRegistry::NameList() const {
  const std::vector<std::string> names = Names();
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
    list += names[i];
  }
  return list;
}

const PlannerEntry* PlannerRegistry::Find(absl::string_view name) const {
  for (const PlannerEntry& e : entries_) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

absl::Status PlannerRegistry::CheckName(absl::string_view name) const {
  if (Find(name) != nullptr) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("unknown planner \"", name, "\" (", NameList(), ")"));
}

std::string SampleBudgetNote() {
  return absl::StrCat("the ", kPlannerMemoryBudgetBytes >> 30, " GiB memory budget of a run at ~",
                      kPlannerBytesPerSample >> 10, " KB per sample, README \"Reliability\"");
}

absl::Status CheckSampleBudget(int64_t samples) {
  if (samples <= kMaxPlannerSamples) return absl::OkStatus();
  const double gb = static_cast<double>(samples) * kPlannerBytesPerSample / 1e9;
  return absl::InvalidArgumentError(
      absl::StrFormat("%d would need about %.1f GB, more than %s: at most %d", samples, gb,
                      SampleBudgetNote(), kMaxPlannerSamples));
}

absl::StatusOr<std::unique_ptr<Planner>> PlannerRegistry::Make(
    absl::string_view name, const PlannerConfig& config) const {
  if (absl::Status s = CheckName(name); !s.ok()) return s;
  if (absl::Status s = CheckSampleBudget(config.samples); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("samples: ", s.message()));
  }
  return Find(name)->make(config);
}

std::vector<std::string> PlannerRegistry::Applicable(const PlanningProblem& problem,
                                                     const PlannerConfig& config) const {
  std::vector<std::string> names;
  for (const PlannerEntry& e : entries_) {
    absl::StatusOr<std::unique_ptr<Planner>> p = e.make(config);
    if (p.ok() && (*p)->CheckApplicable(problem).ok()) names.push_back(e.name);
  }
  return names;
}

}  // namespace kinoplan
