// FMT*PFF plans the kinematic car with the shipped learned steering
// (//models:car), assembled by the composition root and made by the
// registry: on car_forest the plan is solved, passes the independent
// CheckSolution (re-simulated with its own controls, collision-free at the
// exact margin, in bounds, at the goal, cost = integral), and the same seed
// gives the same plan bit for bit.
#include <algorithm>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "learning/car_model.h"
#include "planning/planner_registry.h"
#include "planning/planner_testing.h"
#include "planning/setup.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

std::unique_ptr<PlanningSetup> CarForest() {
  SetupOptions o;
  o.model_dir = FindShippedCarModels().value();  // the caller resolves the default
  return LoadPlanningSetup("data/scenarios/car_forest.json", o).value();
}

PlannerResult Plan(const PlanningSetup& s, int samples, uint64_t seed,
                   const std::string& planner = "fmt_pff", Termination stop = {}) {
  PlannerConfig c;
  c.samples = samples;
  c.seed = seed;
  return CorePlanners().Make(planner, c).value()->Solve(s.problem(), stop);
}

class CarPlannerTest : public testing::TestWithParam<std::string> {};

TEST_P(CarPlannerTest, SolvesCarForestAndPassesTheIndependentCheck) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const PlannerResult r = Plan(*s, 600, 2, GetParam());
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  const absl::Status check = CheckSolution(s->problem(), s->exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
  EXPECT_LE((s->system().Position(r.solution.x.back()) - s->problem().goal_position).norm(),
            s->problem().goal_tolerance);
  EXPECT_LE(r.radius, s->problem().max_radius);  // the learned steering's range
  // Nodes sit where the learned rollout really ended (inexact steering).
  EXPECT_GT(r.stats.steer_calls, 0);
  for (int i = 1; i < r.tree.size(); ++i) {
    EXPECT_LE(r.tree.node(i).edge.end_error, 0.3) << i;  // the default steer_tolerance
  }
}

TEST_P(CarPlannerTest, SameSeedSamePlan) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const PlannerResult a = Plan(*s, 300, 5, GetParam());
  const PlannerResult b = Plan(*s, 300, 5, GetParam());
  ExpectSamePlan(a, b);
  const PlannerResult c = Plan(*s, 300, 6, GetParam());
  EXPECT_NE(a.samples.front(), c.samples.front()) << "the seed must matter";
}

INSTANTIATE_TEST_SUITE_P(PffPlanners, CarPlannerTest,
                         testing::Values("fmt_pff", "fmt_pff_paper"));

// kinoplan's fmt_pff under a time limit (batches 300, 600, ...; no exact
// TPBVP, so no rewire): solved, checked, its anytime log strictly
// decreasing, never worse than its own first batch (fixed n = 300).
TEST(CarFmtPff, AnytimeBatchesAreCheckedAndNoWorseThanTheFirstBatch) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  Termination stop;
  stop.time_limit_s = 1.0;
  const PlannerResult any = Plan(*s, 300, 2, "fmt_pff", stop);
  ASSERT_EQ(any.status, PlannerStatus::kSolved) << any.message;
  const absl::Status check =
      CheckSolution(s->problem(), s->exact_checker(), any.solution, any.cost);
  EXPECT_TRUE(check.ok()) << check;
  ASSERT_FALSE(any.anytime.empty());
  EXPECT_EQ(any.anytime.back().cost, any.cost);
  for (size_t i = 1; i < any.anytime.size(); ++i) {
    EXPECT_LT(any.anytime[i].cost, any.anytime[i - 1].cost);
  }
  const PlannerResult fixed = Plan(*s, 300, 2);
  ASSERT_TRUE(fixed.solved()) << fixed.message;
  // The first batch is the fixed-n run (it finished when a second one began).
  if (any.stats.samples >= 600) {
    EXPECT_EQ(any.anytime.front().cost, fixed.cost);
    EXPECT_LE(any.cost, fixed.cost);
  }
}

TEST(CarPlannerTest, OnlyPlannersWithoutTheFullTpbvpApply) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const std::vector<std::string> applicable = CorePlanners().Applicable(s->problem());
  const auto has = [&](const char* n) {
    return std::find(applicable.begin(), applicable.end(), n) != applicable.end();
  };
  EXPECT_TRUE(has("fmt_pff"));
  EXPECT_TRUE(has("fmt_pff_paper"));
  EXPECT_FALSE(has("fmt"));
  EXPECT_FALSE(has("kino_rrt_star"));
}

}  // namespace
}  // namespace kinoplan
