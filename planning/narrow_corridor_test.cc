// Latent bug 1 of issue 15: when the Monte-Carlo free-area estimate is 0 (no
// draw lands in the free space: a narrow corridor, few draws) the default
// radius used to be the cap, +inf without one, and NeighborIndex aborted the
// process. Now the rule falls back to the 95% upper confidence bound of the
// free measure, every radius is capped by the workspace diagonal, and the
// index accepts any cell size: the planners plan.
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "planning/connection_radius.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"
#include "planning/neighbor_index.h"
#include "planning/sampler.h"
#include "planning/solution_check.h"
#include "planning/setup.h"

namespace kinoplan {
namespace {

constexpr char kCorridor[] = "planning/testdata/di_corridor.json";

TEST(FreeMeasureTest, FallsBackToTheUpperConfidenceBoundOnlyWhenTheEstimateIsZero) {
  EXPECT_EQ(FreeMeasureForRadius(340.0, 400.0, 20000), 340.0);
  EXPECT_NEAR(FreeMeasureForRadius(0.0, 400.0, 1), 400.0 * 0.95, 1e-12);
  // 1 - 0.05^(1/N) ~ 3 / N, the rule of three.
  EXPECT_NEAR(FreeMeasureForRadius(0.0, 400.0, 20000) / 400.0, 3.0 / 20000, 1e-6);
  EXPECT_GT(FreeMeasureForRadius(0.0, 400.0, 20000), 0.0);
}

TEST(ConnectionRadiusRuleTest, FiniteAndCappedByTheDiagonalWhenNoDrawIsFree) {
  std::unique_ptr<PlanningSetup> p = LoadPlanningSetup(kCorridor, {}).value();
  // The premise: the single draw of the estimate is in an obstacle.
  ASSERT_EQ(EstimateFreeArea(*p->problem().collision, 1), 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  const ConnectionRadiusRule rule(*p->problem().collision, 0.0, 1.0, inf, 1);
  EXPECT_NEAR(rule.free_measure(), 400.0 * 0.95, 1e-9);
  const double diagonal = std::sqrt(2.0) * 20.0;
  for (int n : {1, 2, 10, 300, 100000}) {
    const double r = rule.Radius(n);
    EXPECT_TRUE(std::isfinite(r)) << n;
    EXPECT_GT(r, 0.0) << n;
    EXPECT_LE(r, diagonal) << n;
    if (n >= 300) EXPECT_EQ(r, FmtConnectionRadius(2, n, rule.free_measure(), 1.0)) << n;
  }
  // With eta = 3 the rule exceeds the diagonal at n = 2 (2 * 18.3 > 28.3).
  EXPECT_EQ(ConnectionRadiusRule(*p->problem().collision, 0.0, 3.0, inf, 1).Radius(2), diagonal);
  const ConnectionRadiusRule fixed(*p->problem().collision, 100.0, 1.0, inf, 1);
  EXPECT_EQ(fixed.Radius(50), diagonal);
}

TEST(NeighborIndexTest, InfiniteCellSizeAndRadius) {
  NeighborIndex index(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 20),
                      std::numeric_limits<double>::infinity());
  index.Insert(3, Eigen::Vector2d(1, 1));
  index.Insert(1, Eigen::Vector2d(19, 19));
  index.Insert(2, Eigen::Vector2d(10, 2));
  std::vector<int> out;
  index.Radius(Eigen::Vector2d(0, 0), std::numeric_limits<double>::infinity(), &out);
  EXPECT_EQ(out, (std::vector<int>{1, 2, 3}));
  index.Radius(Eigen::Vector2d(0, 0), 2.0, &out);
  EXPECT_EQ(out, (std::vector<int>{3}));
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(18, 18)), 1);
}

// The corridor (1 m wide, 5% of the workspace) is easy once the radius is
// sound: every planner solves it at 300 samples, and the plan is checked.
void ExpectPlans(Planner& planner, const PlanningSetup& p) {
  const PlannerResult r = planner.Solve(p.problem(), Termination{});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << planner.name() << ": " << r.message;
  EXPECT_TRUE(std::isfinite(r.radius) && r.radius > 0) << planner.name() << ": " << r.radius;
  const absl::Status check = CheckSolution(p.problem(), p.exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << planner.name() << ": " << check;
}

TEST(NarrowCorridorTest, FmtStarVariantsDoNotAbortWhenNoFreeAreaDrawIsFree) {
  std::unique_ptr<PlanningSetup> p = LoadPlanningSetup(kCorridor, {}).value();
  for (FmtStarOptions o : {FmtStarOptions::Pff(), FmtStarOptions::Full()}) {
    o.num_samples = 300;
    o.free_area_draws = 1;
    FmtStar planner(o);
    ExpectPlans(planner, *p);
  }
}

TEST(NarrowCorridorTest, KinoRrtStarDoesNotAbortWhenNoFreeAreaDrawIsFree) {
  std::unique_ptr<PlanningSetup> p = LoadPlanningSetup(kCorridor, {}).value();
  KinoRrtStarOptions o;
  o.max_iterations = 300;
  o.free_area_draws = 1;
  KinoRrtStar planner(o);
  ExpectPlans(planner, *p);
}

}  // namespace
}  // namespace kinoplan
