// The OMPL bridge: SST, RRT and KPIECE1 on the double integrator and the car
// (di_forest, car_forest) with short iteration budgets. Every solution they
// return passes the independent CheckSolution (re-simulated from the start
// with its own controls, collision-free at margin 0, in bounds, in the goal
// region, cost = integral), its cost equals the re-integrated cost and the
// cost OMPL accumulated in its state, the anytime log ends at it; the same
// seed gives the same plan whatever ran before in the process; the time
// limit ends a run; bad options and a full goal state are refused naming
// the field.
#include "planning/ompl/ompl_planner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <tuple>

#include "gtest/gtest.h"
#include "learning/car_model.h"
#include "planning/ompl/ompl_planners.h"
#include "planning/planner_registry.h"
#include "planning/planner_testing.h"
#include "planning/setup.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

std::unique_ptr<PlanningSetup> LoadSetup(const std::string& scenario) {
  SetupOptions o;
  if (scenario.rfind("car_", 0) == 0) o.model_dir = FindShippedCarModels().value();
  return LoadPlanningSetup("data/scenarios/" + scenario + ".json", o).value();
}

OmplPlannerOptions Options(OmplAlgorithm algorithm, uint64_t seed, int64_t iterations) {
  OmplPlannerOptions o;
  o.algorithm = algorithm;
  o.seed = seed;
  o.max_iterations = iterations;
  return o;
}

using Case = std::tuple<OmplAlgorithm, std::string>;
class OmplPlannerTest : public testing::TestWithParam<Case> {};

TEST_P(OmplPlannerTest, SolvesAndEverySolutionPassesTheIndependentCheck) {
  const auto& [algorithm, scenario] = GetParam();
  const std::unique_ptr<PlanningSetup> s = LoadSetup(scenario);
  // SST: a budget that finds and improves a solution; RRT / KPIECE1 stop at the first.
  OmplPlanner planner(Options(algorithm, 1, algorithm == OmplAlgorithm::kSst ? 15000 : 60000));
  const PlannerResult r = planner.Solve(s->problem(), Termination{});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  const absl::Status check = CheckSolution(s->problem(), s->exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
  // The cost: our integral of the returned trajectory, and OMPL's own.
  EXPECT_NEAR(r.cost, TrajectoryCost(s->problem().cost, r.solution), 1e-9 * r.cost);
  EXPECT_NEAR(r.cost, planner.last_ompl_cost(), 1e-9 * r.cost);
  EXPECT_LE((s->system().Position(r.solution.x.back()) - s->problem().goal_position).norm(),
            s->problem().goal_tolerance);
  // The anytime log: strictly improving, ending at the solution returned.
  ASSERT_FALSE(r.anytime.empty());
  for (size_t i = 1; i < r.anytime.size(); ++i) {
    EXPECT_LT(r.anytime[i].cost, r.anytime[i - 1].cost) << i;
    EXPECT_GE(r.anytime[i].iteration, r.anytime[i - 1].iteration) << i;
  }
  EXPECT_EQ(r.anytime.back().cost, r.cost);
  if (algorithm != OmplAlgorithm::kSst) {
    EXPECT_EQ(r.anytime.size(), 1u);
  }
  // Piecewise-constant controls within the scenario's (or the default) bounds.
  for (const ControlVector& u : r.solution.u) {
    EXPECT_LE(u.cwiseAbs().maxCoeff(), 2.0 + 1e-12);
  }
  EXPECT_GE(r.stats.samples, r.anytime.back().iteration);
  EXPECT_GT(r.stats.edge_checks, 0);
}

INSTANTIATE_TEST_SUITE_P(
    AllPlanners, OmplPlannerTest,
    testing::Combine(testing::Values(OmplAlgorithm::kSst, OmplAlgorithm::kRrt,
                                     OmplAlgorithm::kKpiece),
                     testing::Values("di_forest", "car_forest")),
    [](const testing::TestParamInfo<Case>& info) {
      return std::string(OmplPlannerName(std::get<0>(info.param))) + "_" + std::get<1>(info.param);
    });

TEST(OmplPlannerDeterminism, SameSeedSamePlanWhateverRanBefore) {
  const std::unique_ptr<PlanningSetup> s = LoadSetup("di_forest");
  for (OmplAlgorithm algorithm : {OmplAlgorithm::kSst, OmplAlgorithm::kRrt, OmplAlgorithm::kKpiece}) {
    const PlannerResult a = OmplPlanner(Options(algorithm, 7, 4000)).Solve(s->problem(), {});
    const PlannerResult other = OmplPlanner(Options(algorithm, 8, 4000)).Solve(s->problem(), {});
    const PlannerResult b = OmplPlanner(Options(algorithm, 7, 4000)).Solve(s->problem(), {});
    ASSERT_EQ(a.status, PlannerStatus::kSolved) << a.message;
    ExpectSamePlan(a, b);
    EXPECT_EQ(a.stats.samples, b.stats.samples);
    ASSERT_EQ(other.status, PlannerStatus::kSolved) << other.message;
    EXPECT_NE(a.cost, other.cost) << OmplPlannerName(algorithm) << ": the seed must matter";
  }
}

TEST(OmplPlannerTermination, TheTimeLimitEndsTheRun) {
  const std::unique_ptr<PlanningSetup> s = LoadSetup("di_forest");
  Termination stop;
  stop.time_limit_s = 0.2;
  OmplPlannerOptions o = Options(OmplAlgorithm::kSst, 1, 1);  // the budget is ignored with a limit
  const PlannerResult r = OmplPlanner(o).Solve(s->problem(), stop);
  EXPECT_TRUE(r.status == PlannerStatus::kSolved || r.status == PlannerStatus::kTimedOut)
      << r.message;
  EXPECT_GT(r.stats.samples, 1);
  EXPECT_GE(r.stats.total_s, 0.2);
  EXPECT_LT(r.stats.total_s, 5.0);  // not a speed claim: the run stopped
}

// Termination::clock = kThreadCpu: sleeping does not spend the budget, and
// a CPU budget ends the run once that much CPU time is spent.
TEST(OmplPlannerTermination, ACpuTimeBudgetCountsThisThreadsCpuTime) {
  const internal::Deadline d(1.0, BudgetClock::kThreadCpu);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LT(d.elapsed_s(), 0.05);
  const std::unique_ptr<PlanningSetup> s = LoadSetup("di_forest");
  Termination stop;
  stop.time_limit_s = 0.2;
  stop.clock = BudgetClock::kThreadCpu;
  const double cpu0 = internal::ThreadCpuSeconds();
  const PlannerResult r = OmplPlanner(Options(OmplAlgorithm::kSst, 1, 1)).Solve(s->problem(), stop);
  const double cpu = internal::ThreadCpuSeconds() - cpu0;
  EXPECT_GE(r.stats.total_s, 0.2);
  EXPECT_GE(cpu, 0.2);
  EXPECT_LT(cpu, 2.0);  // not a speed claim: the run stopped
  for (const AnytimeEntry& e : r.anytime) EXPECT_LE(e.time_s, r.stats.total_s);
}

TEST(OmplPlannerInput, BadOptionsAndAFullGoalStateAreRefusedNamingTheField) {
  OmplPlannerOptions o;
  o.propagation_step_s = 0;
  EXPECT_EQ(o.Validate().message(), "ompl.propagation_step_s: must be finite and > 0, got 0");
  o = OmplPlannerOptions{};
  o.max_control_steps = 0;
  EXPECT_EQ(o.Validate().message(),
            "ompl.max_control_steps: must be >= min_control_steps (1), got 0");
  o = OmplPlannerOptions{};
  o.goal_bias = 2;
  EXPECT_EQ(o.Validate().message(), "ompl.goal_bias: must be in [0, 1], got 2");

  std::unique_ptr<PlanningSetup> s = LoadSetup("di_forest");
  PlanningProblem p = s->problem();
  StateVector goal = p.start;
  goal[0] = p.goal_position[0];
  goal[1] = p.goal_position[1];
  p.goal_state = goal;
  const PlannerResult r = OmplPlanner(OmplPlannerOptions{}).Solve(p, {});
  EXPECT_EQ(r.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(r.message.find("goal_state"), std::string::npos) << r.message;
}

TEST(OmplPlannerRegistry, TheToolsCompositionAddsTheBridgesNamesAfterTheCores) {
  const PlannerRegistry all = CorePlanners().With(OmplPlannerEntries());
  std::vector<std::string> expected = CorePlanners().Names();
  for (const char* n : {"ompl_sst", "ompl_rrt", "ompl_kpiece"}) expected.push_back(n);
  EXPECT_EQ(all.Names(), expected);
  EXPECT_EQ(CorePlanners().Find("ompl_sst"), nullptr);  // the core knows nothing of OMPL
  PlannerConfig c;
  c.samples = 123;
  c.seed = 9;
  c.collision_resolution_s = 0.02;
  for (const PlannerEntry& e : OmplPlannerEntries()) {
    std::unique_ptr<Planner> p = all.Make(e.name, c).value();
    EXPECT_EQ(p->name(), e.name);
    EXPECT_TRUE(e.anytime && e.samples_are_iterations) << e.name;
    const auto& o = dynamic_cast<const OmplPlanner&>(*p).options();
    EXPECT_EQ(o.seed, 9u);
    EXPECT_EQ(o.max_iterations, 123);
    EXPECT_EQ(o.collision_resolution_s, 0.02);
  }
  EXPECT_EQ(all.Make("ompl_prm", c).status().message(),
            "unknown planner \"ompl_prm\" (" + all.NameList() + ")");
}

}  // namespace
}  // namespace kinoplan
