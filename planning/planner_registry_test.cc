// The planner registry: every entry makes the planner it names with the
// config mapped onto that planner's options; unknown names and bad configs
// are InvalidArgument with messages generated from the list
// (ApplicablePlanners is tested in planner_test.cc, beside the steerings it
// needs).
#include "planning/planner_registry.h"

#include <set>
#include <string>

#include "gtest/gtest.h"
#include "planning/fmt_pff.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"

namespace kinoplan {
namespace {

PlannerConfig Config() {
  PlannerConfig c;
  c.samples = 321;
  c.seed = 99;
  c.radius = 2.5;
  c.steer_tolerance = 0.2;
  c.max_radius = 7;
  c.collision_resolution_s = 0.02;
  return c;
}

TEST(PlannerRegistryTest, NamesAreUniqueAndEachEntryMakesThePlannerItNames) {
  std::set<std::string> seen;
  for (const PlannerEntry& e : CorePlanners().entries()) {
    EXPECT_TRUE(seen.insert(e.name).second) << e.name;
    EXPECT_NE(std::string(e.description), "") << e.name;
    absl::StatusOr<std::unique_ptr<Planner>> p = CorePlanners().Make(e.name, Config());
    ASSERT_TRUE(p.ok()) << p.status();
    EXPECT_EQ((*p)->name(), e.name);
    EXPECT_EQ(CorePlanners().Find(e.name), &e);
  }
  EXPECT_EQ(CorePlanners().Names().size(), CorePlanners().entries().size());
  EXPECT_EQ(CorePlanners().Find("astar"), nullptr);
}

TEST(PlannerRegistryTest, TheConfigReachesThePlannersOptions) {
  const PlannerConfig c = Config();
  int checked = 0;
  for (const std::string& name : CorePlanners().Names()) {
    std::unique_ptr<Planner> p = CorePlanners().Make(name, c).value();
    const FmtStarOptions* fmt_options = nullptr;
    if (const auto* fmt = dynamic_cast<const FmtStar*>(p.get())) fmt_options = &fmt->options();
    if (const auto* pff = dynamic_cast<const FmtPff*>(p.get())) {
      fmt_options = &pff->options().fmt;
      EXPECT_EQ(pff->options().radius_floor, FmtPffOptions{}.radius_floor);
      EXPECT_EQ(pff->options().rewire_radius, FmtPffOptions{}.rewire_radius);
      EXPECT_TRUE(CorePlanners().Find(name)->anytime);
    }
    if (fmt_options != nullptr) {
      const FmtStarOptions& o = *fmt_options;
      EXPECT_EQ(o.num_samples, c.samples);
      EXPECT_EQ(o.seed, c.seed);
      EXPECT_EQ(o.radius, c.radius);
      EXPECT_EQ(o.steer_tolerance, c.steer_tolerance);
      EXPECT_EQ(o.max_radius, c.max_radius);
      EXPECT_EQ(o.collision_resolution_s, c.collision_resolution_s);
      EXPECT_EQ(o.radius_eta, FmtStarOptions{}.radius_eta);  // the rest: defaults
      EXPECT_EQ(o.sample_space == FmtStarOptions::SampleSpace::kPartial, name != "fmt");
      ++checked;
    } else if (const auto* rrt = dynamic_cast<const KinoRrtStar*>(p.get())) {
      const KinoRrtStarOptions& o = rrt->options();
      EXPECT_EQ(o.max_iterations, c.samples);
      EXPECT_EQ(o.seed, c.seed);
      EXPECT_EQ(o.radius, c.radius);
      EXPECT_EQ(o.steer_tolerance, c.steer_tolerance);
      EXPECT_EQ(o.max_radius, c.max_radius);
      EXPECT_EQ(o.collision_resolution_s, c.collision_resolution_s);
      EXPECT_EQ(o.max_parent_attempts, KinoRrtStarOptions{}.max_parent_attempts);
      EXPECT_TRUE(CorePlanners().Find(name)->anytime);
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(PlannerRegistryTest, UnknownNameListsTheNames) {
  absl::StatusOr<std::unique_ptr<Planner>> p = CorePlanners().Make("rrt", {});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(p.status().message(), "unknown planner \"rrt\" (" + CorePlanners().NameList() + ")");
  // The sentence form of the list: "a, b or c".
  const std::vector<std::string> names = CorePlanners().Names();
  ASSERT_GE(names.size(), 2u);
  std::string expected;
  for (size_t i = 0; i + 1 < names.size(); ++i) expected += (i ? ", " : "") + names[i];
  expected += " or " + names.back();
  EXPECT_EQ(CorePlanners().NameList(), expected);
}

TEST(PlannerRegistryTest, BadConfigIsInvalidArgumentFromThePlannersOptions) {
  PlannerConfig c;
  c.samples = 0;
  for (const std::string& name : CorePlanners().Names()) {
    absl::StatusOr<std::unique_ptr<Planner>> p = CorePlanners().Make(name, c);
    ASSERT_FALSE(p.ok()) << name;
    EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
  }
  c = PlannerConfig{};
  c.steer_tolerance = -1;
  const absl::StatusOr<std::unique_ptr<Planner>> p = CorePlanners().Make("fmt_pff", c);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("steer_tolerance"), std::string::npos) << p.status();
}

// The memory budget (issue 10): every planner takes the cap itself and
// refuses one more, naming the field, the estimate and the cap.
TEST(PlannerRegistryTest, SamplesBeyondTheMemoryBudgetAreRefusedByEveryPlanner) {
  EXPECT_TRUE(CheckSampleBudget(kMaxPlannerSamples).ok());
  EXPECT_EQ(CheckSampleBudget(100000000).message(),
            "100000000 would need about 2457.6 GB, more than the 4 GiB memory budget of a run "
            "at ~24 KB per sample, README \"Reliability\": at most 160000");
  PlannerConfig c;
  for (const std::string& name : CorePlanners().Names()) {
    c.samples = kMaxPlannerSamples;
    EXPECT_TRUE(CorePlanners().Make(name, c).ok()) << name;
    c.samples = kMaxPlannerSamples + 1;
    absl::StatusOr<std::unique_ptr<Planner>> p = CorePlanners().Make(name, c);
    ASSERT_FALSE(p.ok()) << name;
    EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_EQ(p.status().message().substr(0, 29), "samples: 160001 would need ab") << p.status();
  }
}

}  // namespace
}  // namespace kinoplan
