// RadiusCap: when a planner's radius is a cap rather than what was asked;
// FormatProgress: the progress line of a long run.
#include "tools/plan_lib.h"

#include <limits>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RadiusCapTest, RequestedBeyondTheModelRangeIsCappedByTheProblem) {
  PlannerConfig c;
  c.radius = 10;
  const std::optional<nlohmann::json> cap = RadiusCap(c, /*problem_max_radius=*/4, /*used=*/4);
  ASSERT_TRUE(cap.has_value());
  EXPECT_EQ((*cap)["requested"], 10.0);
  EXPECT_EQ((*cap)["used"], 4.0);
  EXPECT_EQ((*cap)["by"], "learned steering's training range (problem.max_radius)");
}

TEST(RadiusCapTest, TheMaxRadiusFlagIsNamedWhenItIsTheCap) {
  PlannerConfig c;
  c.radius = 3;
  c.max_radius = 2;
  const std::optional<nlohmann::json> cap = RadiusCap(c, kInf, 2);
  ASSERT_TRUE(cap.has_value());
  EXPECT_EQ((*cap)["by"], "--max_radius");
}

TEST(RadiusCapTest, TheRuleRadiusAtTheCapIsReportedWithoutARequest) {
  PlannerConfig c;  // radius 0: the FMT* rule
  const std::optional<nlohmann::json> cap = RadiusCap(c, 4, 4);
  ASSERT_TRUE(cap.has_value());
  EXPECT_TRUE((*cap)["requested"].is_null());
}

TEST(RadiusCapTest, NothingCappedNothingReported) {
  PlannerConfig c;
  c.radius = 4;  // exactly the cap: used as asked
  EXPECT_FALSE(RadiusCap(c, 4, 4).has_value());
  c.radius = 1.5;
  EXPECT_FALSE(RadiusCap(c, 4, 1.5).has_value());
  c.radius = 0;  // the rule below the cap
  EXPECT_FALSE(RadiusCap(c, 4, 2.45).has_value());
  EXPECT_FALSE(RadiusCap(c, kInf, 2.45).has_value());
}

TEST(FormatProgressTest, CountsShareElapsedAndALinearPhaseEta) {
  ProgressUpdate u;
  u.phase = "expanding";
  u.done = 12000;
  u.total = 40000;
  u.elapsed_s = 41.24;
  u.phase_elapsed_s = 30.0;  // 2.5 ms per step, 28,000 to go: 70 s
  EXPECT_EQ(FormatProgress("fmt_pff", u),
            "fmt_pff: expanding 12000 / 40000 (30.0 %), 41.2 s elapsed, ETA 70 s");
  u.time_limit_s = 60.0;  // the limit comes first
  EXPECT_EQ(FormatProgress("fmt_pff", u),
            "fmt_pff: expanding 12000 / 40000 (30.0 %), 41.2 s elapsed, ETA 19 s");
}

TEST(FormatProgressTest, NoTotalNoEta) {
  ProgressUpdate u;
  u.phase = "rewiring";
  u.done = 512;
  u.elapsed_s = 3.0;
  u.phase_elapsed_s = 1.0;
  EXPECT_EQ(FormatProgress("fmt_pff", u), "fmt_pff: rewiring 512, 3.0 s elapsed");
}

TEST(PlanRequestTest, NegativeProgressIntervalNamesTheFlag) {
  PlanRequest req;
  req.progress_s = -1;
  const absl::Status s = req.Validate();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--progress_s"), std::string::npos) << s;
}

}  // namespace
}  // namespace kinoplan
