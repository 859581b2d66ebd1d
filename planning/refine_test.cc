#include "planning/refine.h"

#include <cmath>
#include <string>

#include "dynamics/trajectory.h"
#include "gtest/gtest.h"
#include "planning/refine_test_util.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

std::unique_ptr<StoredPlan> Load(const std::string& name) {
  return LoadStoredPlan("planning/testdata/plans/" + name + "_fmt_pff_1000_seed1.json");
}

// The local optima an independent optimizer (SciPy SLSQP, trapezoidal
// N = 80, obstacles + 0.03 m) reached from the same plans (issue 16).
struct Reference {
  const char* name;
  double optimum;
};

class RefineStoredPlanTest : public ::testing::TestWithParam<Reference> {};

TEST_P(RefineStoredPlanTest, RefinedPassesTheCheckCostsLessAndReachesTheReference) {
  const std::unique_ptr<StoredPlan> p = Load(GetParam().name);
  ASSERT_TRUE(CheckSolution(p->problem, *p->exact, p->plan, p->cost).ok());
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->applied) << r->status;
  EXPECT_EQ(r->status, "refined");
  EXPECT_NEAR(r->cost_before, p->cost, 1e-9 * p->cost);
  // Never invalid, never worse.
  const absl::Status check = CheckSolution(p->problem, *p->exact, r->trajectory, r->cost_after);
  EXPECT_TRUE(check.ok()) << check;
  EXPECT_LE(r->cost_after, r->cost_before);
  EXPECT_EQ(r->cost_after, TrajectoryCost(p->problem.cost, r->trajectory));
  // Within 1.5 % of the independent optimum (or below it).
  EXPECT_LE(r->cost_after, 1.015 * GetParam().optimum)
      << GetParam().name << ": " << r->cost_before << " -> " << r->cost_after;
  EXPECT_GT(r->intervals, 0);
  EXPECT_GT(r->iterations, 0);
  EXPECT_GT(r->time_s, 0);
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, RefineStoredPlanTest,
                         ::testing::Values(Reference{"di_walls", 22.94},
                                           Reference{"car_forest", 15.53},
                                           Reference{"car_walls", 19.56}),
                         [](const ::testing::TestParamInfo<Reference>& info) {
                           return std::string(info.param.name);
                         });

TEST(RefinePlanTest, DiForestIsRefinedAndChecked) {
  const std::unique_ptr<StoredPlan> p = Load("di_forest");
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_TRUE(r->applied) << r->status;
  EXPECT_TRUE(CheckSolution(p->problem, *p->exact, r->trajectory, r->cost_after).ok());
  EXPECT_LT(r->cost_after, 0.8 * r->cost_before);
}

TEST(RefinePlanTest, RefiningARefinedTrajectoryIsAFixedPoint) {
  // At the refiner level with the same mesh (RefinePlan's mesh rule would
  // pick a new N for the shorter duration, a different discretisation).
  for (const std::string name : {"di_walls", "car_walls"}) {
    const std::unique_ptr<StoredPlan> p = Load(name);
    auto refiner = TrajectoryRefiner::Create(*p->system, p->problem.cost);
    ASSERT_TRUE(refiner.ok());
    RefinementProblem rp;
    rp.start = p->problem.start;
    rp.obstacles = p->exact->obstacles();
    rp.workspace_min = p->exact->workspace_min();
    rp.workspace_max = p->exact->workspace_max();
    rp.goal_position = p->problem.goal_position;
    rp.goal_tolerance = p->problem.goal_tolerance;
    rp.safety_margin = 0.03;
    absl::StatusOr<RefinementResult> once = (*refiner)->Refine(rp, p->plan);
    ASSERT_TRUE(once.ok() && once->ok());
    rp.intervals = once->intervals;
    absl::StatusOr<RefinementResult> twice = (*refiner)->Refine(rp, once->trajectory);
    ASSERT_TRUE(twice.ok() && twice->ok()) << (twice.ok() ? twice->message : "");
    EXPECT_LT(std::abs(twice->cost - once->cost), 1e-6 * once->cost)
        << name << ": " << once->cost << " then " << twice->cost;
  }
}

RefinementProblem ProblemOf(const StoredPlan& p) {
  RefinementProblem rp;
  rp.start = p.problem.start;
  rp.obstacles = p.exact->obstacles();
  rp.workspace_min = p.exact->workspace_min();
  rp.workspace_max = p.exact->workspace_max();
  rp.goal_position = p.problem.goal_position;
  rp.goal_tolerance = p.problem.goal_tolerance;
  return rp;
}

TEST(RefinePlanTest, AJumpAcrossAWallIsCaughtAndSolvedAgain) {
  // With Ipopt's default mu_init = 0.1 the first solve of di_walls moves
  // points that were far from a wall through it (cost ~10.7); they come out
  // near a wall not imposed on them, so the refiner solves again from the
  // plan with those constraints added: the way around the walls.
  const std::unique_ptr<StoredPlan> p = Load("di_walls");
  TrajectoryRefinerOptions o;
  o.ipopt.mu_init = 0.1;
  auto refiner = TrajectoryRefiner::Create(*p->system, p->problem.cost, o);
  ASSERT_TRUE(refiner.ok());
  absl::StatusOr<RefinementResult> r = (*refiner)->Refine(ProblemOf(*p), p->plan);
  ASSERT_TRUE(r.ok() && r->ok()) << (r.ok() ? r->message : r.status().ToString());
  EXPECT_GE(r->rounds, 2);
  EXPECT_TRUE(CheckSolution(p->problem, *p->exact, r->trajectory, r->cost).ok());
  EXPECT_GT(r->cost, 22.0);  // not through a wall (the way around costs ~22.9)
  EXPECT_LT(r->cost, p->cost);
}

TEST(RefinePlanTest, ASlowPlanWhosePointsMoveFarIsRefinedOnTheFirstAttempt) {
  // Kinodynamic FMT*'s 300-sample di_forest plan (34.5, 25.8 s) is far from
  // its optimum: the first solve moves points into discs not imposed on
  // them. That is a violation, solved again from the plan with those discs
  // added; it must not be taken for tunnelling (points inside a disc make
  // their segment pass through it), which once sent it through all three
  // attempts and the fallback in 68 s, unrefined (the soak found it).
  const std::unique_ptr<StoredPlan> p =
      LoadStoredPlan("planning/testdata/plans/di_forest_fmt_300_seed1.json");
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->applied) << r->status;
  EXPECT_EQ(r->attempts, 1) << r->status;
  EXPECT_LT(r->cost_after, 0.6 * r->cost_before);
  EXPECT_TRUE(CheckSolution(p->problem, *p->exact, r->trajectory, r->cost_after).ok());
}

TEST(RefinePlanTest, HoldingTheHomotopyReachesTheSameOptimumOnTheShippedPlans) {
  // The half-plane formulation (the fallback's, or hold_homotopy) keeps each
  // point on its side of every box: on the shipped plans it finds the same
  // way and, within its rounds' tolerance, the same cost.
  for (const std::string name : {"di_walls", "car_walls"}) {
    const std::unique_ptr<StoredPlan> p = Load(name);
    TrajectoryRefinerOptions o;
    o.hold_homotopy = true;
    auto held = TrajectoryRefiner::Create(*p->system, p->problem.cost, o);
    auto plain = TrajectoryRefiner::Create(*p->system, p->problem.cost);
    ASSERT_TRUE(held.ok() && plain.ok());
    absl::StatusOr<RefinementResult> h = (*held)->Refine(ProblemOf(*p), p->plan);
    absl::StatusOr<RefinementResult> d = (*plain)->Refine(ProblemOf(*p), p->plan);
    ASSERT_TRUE(h.ok() && h->ok() && d.ok() && d->ok()) << name;
    EXPECT_GT(h->rounds, 1) << name;  // re-linearised
    EXPECT_EQ(d->rounds, 1) << name;
    EXPECT_TRUE(d->fallback.empty()) << name << ": " << d->fallback;
    EXPECT_TRUE(CheckSolution(p->problem, *p->exact, h->trajectory, h->cost).ok()) << name;
    EXPECT_NEAR(h->cost, d->cost, 5e-3 * d->cost) << name;
  }
}

TEST(RefinePlanTest, WhenIpoptFailsThePlanIsReturnedUnchangedWithTheReason) {
  const std::unique_ptr<StoredPlan> p = Load("car_forest");
  RefineOptions o;
  o.refiner.ipopt.max_iterations = 2;
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan, 0, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->applied);
  EXPECT_NE(r->status.find("Ipopt"), std::string::npos) << r->status;
  EXPECT_EQ(r->cost_after, r->cost_before);
  EXPECT_EQ(r->trajectory.t, p->plan.t);
  EXPECT_EQ(r->trajectory.x, p->plan.x);
  EXPECT_EQ(r->trajectory.u, p->plan.u);
}

TEST(RefinePlanTest, ATimeLimitStopsIpoptAndReturnsThePlanUnchanged) {
  const std::unique_ptr<StoredPlan> p = Load("car_forest");  // about 50 ms unlimited
  RefineOptions o;
  o.time_limit_s = 0.002;
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan, 0, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->applied);
  EXPECT_NE(r->status.find("time limit"), std::string::npos) << r->status;
  EXPECT_EQ(r->cost_after, r->cost_before);
  EXPECT_EQ(r->trajectory.x, p->plan.x);
  EXPECT_EQ(r->trajectory.u, p->plan.u);
  EXPECT_LT(r->time_s, 2.0);  // generous: stopped, not a speed claim
  o.time_limit_s = 0.0;
  EXPECT_EQ(RefinePlan(p->problem, *p->exact, p->plan, 0, o).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(RefinePlanTest, ACoarseMeshIsRetriedFinerAndNeverReturnsAnUncheckedTrajectory) {
  // A coarse mesh without any margin (no chord margin either): the curve
  // between knots and midpoints cuts the walls' corners; the retries double
  // mesh and margin.
  const std::unique_ptr<StoredPlan> p = Load("di_walls");
  RefineOptions o;
  o.refiner.min_intervals = 30;
  o.refiner.max_intervals = 30;
  o.refiner.intervals_per_edge = 0;
  o.refiner.chord_margin = false;
  o.safety_margin = 0.0;
  o.retries = 3;
  absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan, 0, o);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GT(r->attempts, 1) << r->status;
  EXPECT_TRUE(CheckSolution(p->problem, *p->exact, r->trajectory, r->cost_after).ok());
  EXPECT_LE(r->cost_after, r->cost_before);
  if (!r->applied) {
    EXPECT_EQ(r->trajectory.x, p->plan.x);
    EXPECT_NE(r->status.find("not refined"), std::string::npos);
  }
}

TEST(RefinePlanTest, BadPlansAreInvalidArguments) {
  const std::unique_ptr<StoredPlan> p = Load("di_walls");
  const auto message = [&](const Trajectory& plan) {
    absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, plan);
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
    return std::string(r.status().message());
  };
  Trajectory moved = p->plan;
  for (StateVector& x : moved.x) x[0] += 0.01;
  EXPECT_NE(message(moved).find("x[0] is not problem.start"), std::string::npos);
  Trajectory nan = p->plan;
  nan.u[10][0] = std::nan("");
  EXPECT_NE(message(nan).find("plan"), std::string::npos);
  Trajectory sizes = p->plan;
  sizes.x.pop_back();
  EXPECT_NE(message(sizes).find("plan"), std::string::npos);
  Trajectory pushed = p->plan;  // consistent sizes, but no longer its own re-simulation
  pushed.u[20][1] += 0.5;
  EXPECT_NE(message(pushed).find("solution check"), std::string::npos);
  PlanningProblem no_system = p->problem;
  no_system.system = nullptr;
  EXPECT_EQ(RefinePlan(no_system, *p->exact, p->plan).status().code(),
            absl::StatusCode::kInvalidArgument);
  RefineOptions bad;
  bad.safety_margin = -1;
  EXPECT_EQ(RefinePlan(p->problem, *p->exact, p->plan, 0, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace kinoplan
