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

PlannerResult Plan(const PlanningSetup& s, int samples, uint64_t seed) {
  PlannerConfig c;
  c.samples = samples;
  c.seed = seed;
  return MakePlanner("fmt_pff", c).value()->Solve(s.problem(), Termination{});
}

TEST(CarPlannerTest, FmtPffSolvesCarForestAndPassesTheIndependentCheck) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const PlannerResult r = Plan(*s, 600, 2);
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

TEST(CarPlannerTest, SameSeedSamePlan) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const PlannerResult a = Plan(*s, 300, 5);
  const PlannerResult b = Plan(*s, 300, 5);
  ExpectSamePlan(a, b);
  const PlannerResult c = Plan(*s, 300, 6);
  EXPECT_NE(a.samples.front(), c.samples.front()) << "the seed must matter";
}

TEST(CarPlannerTest, OnlyPlannersWithoutTheFullTpbvpApply) {
  const std::unique_ptr<PlanningSetup> s = CarForest();
  const std::vector<std::string> applicable = ApplicablePlanners(s->problem());
  const auto has = [&](const char* n) {
    return std::find(applicable.begin(), applicable.end(), n) != applicable.end();
  };
  EXPECT_TRUE(has("fmt_pff"));
  EXPECT_FALSE(has("fmt"));
  EXPECT_FALSE(has("kino_rrt_star"));
}

}  // namespace
}  // namespace kinoplan
