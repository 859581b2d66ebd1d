// One contract suite over every planner of the registry (FMT*PFF,
// kinodynamic FMT*, Kino-RRT*, ...): on di_forest and di_walls with several
// seeds each solves, and its solution passes the independent CheckSolution;
// the same seed gives the same result; an enclosed goal gives kNoSolution
// quickly; a full goal state is reached exactly; a steering without the full
// TPBVP is refused where it is needed and works with FMT*PFF (with inexact
// steering) where it is not.
#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gtest/gtest.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"
#include "planning/planner_registry.h"
#include "planning/planner_testing.h"
#include "planning/setup.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

std::unique_ptr<Planner> NewPlanner(const std::string& name, int samples, uint64_t seed) {
  PlannerConfig config;
  config.samples = samples;
  config.seed = seed;
  return CorePlanners().Make(name, config).value();
}

// Samples that solve the shipped scenarios reliably and keep the suite fast.
int SamplesFor(const std::string& planner) {
  if (planner == "fmt") return 1500;  // full-state samples connect less often
  return 600;
}

using Param = std::tuple<std::string, std::string, int>;  // planner, scenario, seed

class PlannerContractTest : public testing::TestWithParam<Param> {};

TEST_P(PlannerContractTest, SolvesAndPassesTheIndependentCheck) {
  const auto& [planner_name, scenario, seed] = GetParam();
  auto p = LoadPlanningSetup("data/scenarios/" + scenario + ".json", {}).value();
  auto planner = NewPlanner(planner_name, SamplesFor(planner_name), seed);
  EXPECT_EQ(planner->name(), planner_name);
  const PlannerResult r = planner->Solve(p->problem(), Termination{});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  EXPECT_TRUE(std::isfinite(r.cost));
  EXPECT_GT(r.cost, 0.0);
  const absl::Status check = CheckSolution(p->problem(), p->exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
  EXPECT_FALSE(r.anytime.empty());
  EXPECT_DOUBLE_EQ(r.anytime.back().cost, r.cost);
  for (size_t i = 1; i < r.anytime.size(); ++i) {
    EXPECT_LT(r.anytime[i].cost, r.anytime[i - 1].cost);
    EXPECT_GE(r.anytime[i].time_s, r.anytime[i - 1].time_s);
  }
  // The tree's costs are true costs: every node is its parent's plus its edge's.
  for (int i = 1; i < r.tree.size(); ++i) {
    const TreeNode& n = r.tree.node(i);
    EXPECT_NEAR(n.cost, r.tree.node(n.parent).cost + n.edge.cost, 1e-9 * (1 + n.cost));
    EXPECT_NEAR(n.edge.cost, TrajectoryCost(p->problem().cost, r.tree.EdgeTrajectory(i)),
                1e-9 * (1 + n.edge.cost));
  }
  EXPECT_GT(r.stats.segcost_evaluations, 0);
  EXPECT_GT(r.stats.steer_calls, 0);
  EXPECT_GT(r.stats.edge_checks, 0);
  EXPECT_GT(r.stats.neighbor_queries, 0);
}

TEST_P(PlannerContractTest, SameSeedSameResult) {
  const auto& [planner_name, scenario, seed] = GetParam();
  if (seed != 1) GTEST_SKIP() << "once per planner and scenario";
  auto p = LoadPlanningSetup("data/scenarios/" + scenario + ".json", {}).value();
  const PlannerResult a = NewPlanner(planner_name, 300, seed)->Solve(p->problem(), Termination{});
  const PlannerResult b = NewPlanner(planner_name, 300, seed)->Solve(p->problem(), Termination{});
  ExpectSamePlan(a, b);
  const PlannerResult c =
      NewPlanner(planner_name, 300, seed + 100)->Solve(p->problem(), Termination{});
  EXPECT_NE(a.samples.front(), c.samples.front()) << "the seed must matter";
}

TEST_P(PlannerContractTest, EnclosedGoalIsNoSolutionQuickly) {
  const auto& [planner_name, scenario, seed] = GetParam();
  if (seed != 1 || scenario != "di_forest") GTEST_SKIP() << "once per planner";
  auto p = LoadPlanningSetup("planning/testdata/di_enclosed.json", {}).value();
  const auto start = std::chrono::steady_clock::now();
  const PlannerResult r = NewPlanner(planner_name, 500, seed)->Solve(p->problem(), Termination{});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, PlannerStatus::kNoSolution) << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.solution.empty());
  EXPECT_LT(seconds, 20.0);  // generous: a hang, not a speed claim
}

TEST_P(PlannerContractTest, ReachesAFullGoalStateExactly) {
  const auto& [planner_name, scenario, seed] = GetParam();
  if (scenario != "di_forest") GTEST_SKIP() << "once per planner and seed";
  auto p = LoadPlanningSetup("planning/testdata/di_stop_at_goal.json", {}).value();
  ASSERT_TRUE(p->problem().goal_state.has_value());
  const PlannerResult r =
      NewPlanner(planner_name, SamplesFor(planner_name), seed)->Solve(p->problem(), Termination{});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  EXPECT_LE((r.solution.x.back() - *p->problem().goal_state).cwiseAbs().maxCoeff(), 1e-9);
  const absl::Status check = CheckSolution(p->problem(), p->exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
}

TEST_P(PlannerContractTest, TimeLimitIsHonoured) {
  const auto& [planner_name, scenario, seed] = GetParam();
  if (seed != 1 || scenario != "di_walls") GTEST_SKIP() << "once per planner";
  auto p = LoadPlanningSetup("data/scenarios/di_walls.json", {}).value();
  Termination stop;
  stop.time_limit_s = 0.02;
  // The most samples the memory budget allows (planner_registry.h).
  const PlannerResult r =
      NewPlanner(planner_name, kMaxPlannerSamples, seed)->Solve(p->problem(), stop);
  EXPECT_NE(r.status, PlannerStatus::kInvalidInput) << r.message;
  if (!r.solved()) {
    EXPECT_EQ(r.status, PlannerStatus::kTimedOut) << r.message;
  }
  // 160,000 samples take seconds; the limit must stop sampling and search alike.
  EXPECT_LT(r.stats.total_s, 0.5);
}

// Progress reports (Termination::progress) change nothing in the plan; every
// report is well formed (a known phase, done <= total when known, clocks
// that do not run backwards) and the main loop reports its step count.
TEST_P(PlannerContractTest, ProgressReportsLeaveThePlanUnchanged) {
  const auto& [planner_name, scenario, seed] = GetParam();
  if (seed != 1 || scenario != "di_forest") GTEST_SKIP() << "once per planner";
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  const PlannerResult quiet = NewPlanner(planner_name, 300, seed)->Solve(p->problem(), Termination{});
  std::vector<ProgressUpdate> updates;
  Termination watched;
  watched.progress = [&updates](const ProgressUpdate& u) { updates.push_back(u); };
  watched.progress_interval_s = 1e-9;  // every step
  const PlannerResult loud = NewPlanner(planner_name, 300, seed)->Solve(p->problem(), watched);
  ExpectSamePlan(quiet, loud);
  ASSERT_FALSE(updates.empty());
  const std::vector<std::string> phases = {"sampling", "expanding", "rewiring", "iterating"};
  int64_t main_loop_steps = 0;
  for (size_t i = 0; i < updates.size(); ++i) {
    const ProgressUpdate& u = updates[i];
    EXPECT_NE(std::find(phases.begin(), phases.end(), std::string(u.phase)), phases.end())
        << u.phase;
    EXPECT_GE(u.done, 0);
    if (u.total > 0) EXPECT_LE(u.done, u.total) << u.phase;
    EXPECT_GE(u.phase_elapsed_s, 0.0);
    EXPECT_LE(u.phase_elapsed_s, u.elapsed_s);
    if (i > 0) EXPECT_GE(u.elapsed_s, updates[i - 1].elapsed_s);
    const std::string phase = u.phase;
    if (phase == "expanding" || phase == "iterating") main_loop_steps = std::max(main_loop_steps, u.done);
  }
  EXPECT_GT(main_loop_steps, 0);
  // Bad interval: refused, not a busy loop.
  watched.progress_interval_s = 0.0;
  EXPECT_EQ(NewPlanner(planner_name, 300, seed)->Solve(p->problem(), watched).status,
            PlannerStatus::kInvalidInput);
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerContractTest,
                         testing::Combine(testing::ValuesIn(CorePlanners().Names()),
                                          testing::Values("di_forest", "di_walls"),
                                          testing::Values(1, 2, 3)),
                         [](const testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param) +
                                  "_seed" + std::to_string(std::get<2>(info.param));
                         });

// A steering like the later learned car steering: PFF only, inexact (ends a
// little off its target), no full TPBVP. It forwards to the DI closed form
// towards a target displaced by a deterministic offset of 0.1.
class InexactPffOnly final : public Steering {
 public:
  explicit InexactPffOnly(Steering* exact) : exact_(exact) {}
  const System& system() const override { return exact_->system(); }
  const RunningCost& running_cost() const override { return exact_->running_cost(); }
  bool partial_is_exact() const override { return false; }
  bool supports_full() const override { return false; }

 private:
  static Eigen::Vector2d Off(const Eigen::Vector2d& to) {
    const double a = 12.9898 * to.x() + 78.233 * to.y();
    return to + 0.1 * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  double DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                          double* duration) override {
    return exact_->SegCostPartial(from, to, duration);  // an estimate, as a network's is
  }
  bool DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to, Edge* edge) override {
    if (!exact_->SteerPartial(from, Off(to), edge)) return false;
    edge->end_error = (system().Position(edge->end_state) - to).norm();
    return true;
  }
  Steering* exact_;
};

TEST(PlannerCapabilities, InexactPffSteeringPlugsIntoFmtPffWithoutChanges) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  InexactPffOnly inexact(&p->steering());
  PlanningProblem problem = p->problem();
  problem.steering = &inexact;
  // The goal edge must end within min(0.3, goal tolerance) of the goal; an
  // offset of 0.1 does.
  const PlannerResult r = FmtStar(FmtStarOptions::Pff()).Solve(problem, Termination{});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  const absl::Status check = CheckSolution(problem, p->exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
  // Nodes sit where the steering ended, not on their samples.
  int off = 0;
  for (int i = 1; i < r.tree.size(); ++i) off += r.tree.node(i).edge.end_error > 0.05;
  EXPECT_GT(off, r.tree.size() / 2);
}

TEST(PlannerCapabilities, PlannersNeedingTheFullTpbvpRefuseWithoutIt) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  InexactPffOnly inexact(&p->steering());
  PlanningProblem problem = p->problem();
  problem.steering = &inexact;
  for (const char* name : {"fmt", "kino_rrt_star"}) {
    const PlannerResult r = NewPlanner(name, 100, 1)->Solve(problem, Termination{});
    EXPECT_EQ(r.status, PlannerStatus::kInvalidInput) << name;
    EXPECT_NE(r.message.find("supports_full"), std::string::npos) << r.message;
  }
  // A full goal state needs it for FMT*PFF as well.
  problem.goal_state = StateVector(p->problem().start.size());
  *problem.goal_state << problem.goal_position, 0, 0;
  const PlannerResult r = FmtStar(FmtStarOptions::Pff()).Solve(problem, Termination{});
  EXPECT_EQ(r.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(r.message.find("goal_state"), std::string::npos) << r.message;
}

// The registry's applicable list is what CheckApplicable accepts: every
// planner for the DI's closed forms, none that needs SteerFull for a PFF-only
// steering, none for an invalid problem or config.
TEST(PlannerCapabilities, ApplicablePlannersAreThoseCheckApplicableAccepts) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  EXPECT_EQ(CorePlanners().Applicable(p->problem()), CorePlanners().Names());
  InexactPffOnly inexact(&p->steering());
  PlanningProblem problem = p->problem();
  problem.steering = &inexact;
  const std::vector<std::string> applicable = CorePlanners().Applicable(problem);
  for (const std::string& name : CorePlanners().Names()) {
    const bool ok = CorePlanners().Make(name, {}).value()->CheckApplicable(problem).ok();
    EXPECT_EQ(ok, std::count(applicable.begin(), applicable.end(), name) == 1) << name;
  }
  EXPECT_EQ(std::count(applicable.begin(), applicable.end(), "fmt_pff"), 1);
  EXPECT_EQ(std::count(applicable.begin(), applicable.end(), "fmt"), 0);
  EXPECT_EQ(std::count(applicable.begin(), applicable.end(), "kino_rrt_star"), 0);
  problem.start[0] = 4;  // inside the disc at (4, 4): nothing applies
  problem.start[1] = 4;
  EXPECT_TRUE(CorePlanners().Applicable(problem).empty());
  PlannerConfig bad;
  bad.samples = 0;
  EXPECT_TRUE(CorePlanners().Applicable(p->problem(), bad).empty());
}

TEST(PlannerCapabilities, BadInputIsInvalidInputNotACrash) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  PlanningProblem problem = p->problem();
  problem.start[0] = 4.0;  // inside the circle at (4, 4)
  problem.start[1] = 4.0;
  PlannerResult r = FmtStar(FmtStarOptions::Pff()).Solve(problem, Termination{});
  EXPECT_EQ(r.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(r.message.find("problem.start"), std::string::npos) << r.message;
  FmtStarOptions bad;
  bad.num_samples = 0;
  r = FmtStar(bad).Solve(p->problem(), Termination{});
  EXPECT_EQ(r.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(r.message.find("num_samples"), std::string::npos) << r.message;
  KinoRrtStarOptions bad_rrt;
  bad_rrt.steer_tolerance = -1;
  r = KinoRrtStar(bad_rrt).Solve(p->problem(), Termination{});
  EXPECT_EQ(r.status, PlannerStatus::kInvalidInput);
  EXPECT_NE(r.message.find("steer_tolerance"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace kinoplan
