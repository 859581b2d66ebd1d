// kinoplan's FMT*PFF (fmt_pff.h): with every deviation off it is
// fmt_pff_paper bit for bit (the same sample stream); the rewire pass never
// costs more than the same tree without it; batches (bounded by max_samples,
// so deterministic) are monotone, logged strictly decreasing, the result
// passes CheckSolution and the same seed gives the same plan; a time limit
// returns the best so far.
#include "planning/fmt_pff.h"

#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "planning/fmt_star.h"
#include "planning/planner_testing.h"
#include "planning/setup.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

FmtPffOptions Options(int n, uint64_t seed) {
  FmtPffOptions o;
  o.fmt.num_samples = n;
  o.fmt.seed = seed;
  return o;
}

Termination Limit(double s) {
  Termination t;
  t.time_limit_s = s;
  return t;
}

void ExpectChecked(const PlanningSetup& s, const PlannerResult& r) {
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  const absl::Status check = CheckSolution(s.problem(), s.exact_checker(), r.solution, r.cost);
  EXPECT_TRUE(check.ok()) << check;
  ASSERT_FALSE(r.anytime.empty());
  EXPECT_EQ(r.anytime.back().cost, r.cost);
  for (size_t i = 1; i < r.anytime.size(); ++i) {
    EXPECT_LT(r.anytime[i].cost, r.anytime[i - 1].cost) << i;
    EXPECT_GE(r.anytime[i].time_s, r.anytime[i - 1].time_s) << i;
    EXPECT_GE(r.anytime[i].iteration, r.anytime[i - 1].iteration) << i;
  }
}

class FmtPffTest : public testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<PlanningSetup> Setup() const {
    return LoadPlanningSetup("data/scenarios/" + GetParam() + ".json", {}).value();
  }
};

TEST_P(FmtPffTest, DeviationsOffIsThePaperBitForBit) {
  auto s = Setup();
  FmtPffOptions o = Options(400, 3);
  o.radius_floor = 0.0;
  o.exact_rewire = false;
  FmtStarOptions paper = FmtStarOptions::Pff();
  paper.num_samples = 400;
  paper.seed = 3;
  ExpectSamePlan(FmtPff(o).Solve(s->problem(), {}), FmtStar(paper).Solve(s->problem(), {}));
}

TEST_P(FmtPffTest, RewireNeverCostsMoreThanTheSameTree) {
  auto s = Setup();
  for (uint64_t seed : {1, 2, 3}) {
    FmtPffOptions off = Options(500, seed);
    off.exact_rewire = false;
    const PlannerResult a = FmtPff(off).Solve(s->problem(), {});
    const PlannerResult b = FmtPff(Options(500, seed)).Solve(s->problem(), {});
    ExpectChecked(*s, b);
    ASSERT_TRUE(a.solved()) << a.message;
    EXPECT_LE(b.cost, a.cost) << seed;
    EXPECT_EQ(b.anytime.front().cost, a.cost) << "the FMT solution is logged first";
    EXPECT_EQ(b.stats.samples, 500) << "no time limit: one batch";
  }
}

// Deviation 8 (in a fixed-n run only with descent_without_time_limit): with
// the velocity descent after each rewire pass the plan is at most as costly
// as with the passes alone on the shipped worlds (seeds 1-3; not an
// invariant: the later passes' through states depend on the graph, which
// the descended chain enlarges), and passes the check.
TEST_P(FmtPffTest, VelocityDescentNeverCostsMoreThanThePassesAlone) {
  auto s = Setup();
  for (uint64_t seed : {1, 2, 3}) {
    FmtPffOptions on = Options(500, seed);
    on.descent_without_time_limit = true;
    const PlannerResult a = FmtPff(Options(500, seed)).Solve(s->problem(), {});
    const PlannerResult b = FmtPff(on).Solve(s->problem(), {});
    ASSERT_TRUE(a.solved()) << a.message;
    ExpectChecked(*s, b);
    EXPECT_LE(b.cost, a.cost * (1 + 1e-9)) << seed;
    // Without a time limit and without the option, the descent is off: the
    // plan is the one without it, bit for bit.
    FmtPffOptions off = Options(500, seed);
    off.velocity_descent = false;
    ExpectSamePlan(a, FmtPff(off).Solve(s->problem(), {}));
  }
}

TEST_P(FmtPffTest, BatchesAreMonotoneCheckedAndDeterministic) {
  auto s = Setup();
  FmtPffOptions o = Options(250, 1);
  o.max_samples = 1000;  // batches 250, 500, 1000 within a limit never reached
  o.first_report_wait = 0.0;  // deviation 6 alone (9 makes the first entry timing-dependent)
  const PlannerResult a = FmtPff(o).Solve(s->problem(), Limit(1000));
  ExpectChecked(*s, a);
  EXPECT_EQ(a.stats.samples, 1000);
  const PlannerResult b = FmtPff(o).Solve(s->problem(), Limit(1000));
  ExpectSamePlan(a, b);
  ASSERT_EQ(a.anytime.size(), b.anytime.size());
  for (size_t i = 0; i < a.anytime.size(); ++i) {
    EXPECT_EQ(a.anytime[i].cost, b.anytime[i].cost);
    EXPECT_EQ(a.anytime[i].iteration, b.anytime[i].iteration);
  }
  // Never worse than its first batch alone (the fixed-n run); on di_walls
  // 250 samples of seed 1 reach no goal, and a later batch solves.
  const PlannerResult first = FmtPff(Options(250, 1)).Solve(s->problem(), {});
  if (first.solved()) {
    EXPECT_LE(a.cost, first.cost);
    // Deviation 6: batch 0's first entry is the path pass's, never costlier
    // than Algorithm 1's; with it off, Algorithm 1's solution comes first.
    EXPECT_LE(a.anytime.front().cost, first.anytime.front().cost);
    FmtPffOptions raw = o;
    raw.report_after_path_rewire = false;
    const PlannerResult c = FmtPff(raw).Solve(s->problem(), Limit(1000));
    ExpectSamePlan(a, c);
    EXPECT_EQ(c.anytime.front().cost, first.anytime.front().cost);
    ASSERT_GE(c.anytime.size(), 2u);
    EXPECT_EQ(a.anytime.front().cost, c.anytime[1].cost) << "the path pass improves on both";
    // Deviation 9, waiting without end for batch 0's plain full pass: the
    // same plan; the log is deviation 6's with the path pass's entry
    // dropped when the plain pass logged below it.
    FmtPffOptions wait = o;
    wait.first_report_wait = 1e9;
    const PlannerResult d = FmtPff(wait).Solve(s->problem(), Limit(1000));
    ExpectSamePlan(a, d);
    const size_t dropped = a.anytime.size() - d.anytime.size();
    ASSERT_LE(dropped, 1u);
    for (size_t i = 0; i < d.anytime.size(); ++i) {
      EXPECT_EQ(d.anytime[i].cost, a.anytime[i + dropped].cost) << i;
      EXPECT_EQ(d.anytime[i].iteration, a.anytime[i + dropped].iteration) << i;
    }
  } else {
    EXPECT_EQ(first.status, PlannerStatus::kNoSolution) << first.message;
    EXPECT_GT(a.anytime.front().iteration, first.anytime.empty() ? 0 : 1);
  }
}

TEST_P(FmtPffTest, TimeLimitReturnsTheBestSoFar) {
  auto s = Setup();
  const PlannerResult r = FmtPff(Options(250, 2)).Solve(s->problem(), Limit(0.3));
  EXPECT_LT(r.stats.total_s, 1.5);  // generous: a hang, not a speed claim
  if (r.solved()) ExpectChecked(*s, r);
  else EXPECT_EQ(r.status, PlannerStatus::kTimedOut) << r.message;
}

// With refine on, every new best is refined: the log (tree and refined
// costs) is strictly decreasing and ends at the best refinement, which
// passes the exact check and costs no more than the best tree solution; the
// tree search itself is unchanged, and the same seed gives the same
// refinement.
TEST_P(FmtPffTest, RefinesEachNewBestSolution) {
  auto s = Setup();
  FmtPffOptions o = Options(250, 1);
  o.max_samples = 1000;
  const PlannerResult plain = FmtPff(o).Solve(s->problem(), Limit(1000));
  o.refine = true;
  o.refine_checker = &s->exact_checker();
  const PlannerResult a = FmtPff(o).Solve(s->problem(), Limit(1000));
  ASSERT_EQ(a.status, PlannerStatus::kSolved) << a.message;
  ExpectSamePlan(plain, a);  // refinement changes nothing of the search
  ASSERT_TRUE(a.refinement.has_value());
  const RefinedPlan& f = *a.refinement;
  EXPECT_TRUE(f.applied) << f.status;
  EXPECT_LE(f.cost_after, a.cost);
  EXPECT_LE(f.cost_after, f.cost_before);
  EXPECT_TRUE(CheckSolution(s->problem(), s->exact_checker(), a.solution, a.cost).ok());
  const absl::Status check =
      CheckSolution(s->problem(), s->exact_checker(), f.trajectory, f.cost_after);
  EXPECT_TRUE(check.ok()) << check;
  ASSERT_FALSE(a.anytime.empty());
  EXPECT_EQ(a.anytime.back().cost, f.cost_after);
  // The tree's entries are the plain run's that beat every earlier refined cost.
  for (const AnytimeEntry& e : plain.anytime) {
    bool refined_below = false, logged = false;
    for (const AnytimeEntry& g : a.anytime) {
      if (g.cost == e.cost && g.iteration == e.iteration) logged = true;
      if (!logged && g.cost <= e.cost) refined_below = true;
    }
    EXPECT_TRUE(logged || refined_below) << e.cost;
  }
  for (size_t i = 1; i < a.anytime.size(); ++i) {
    EXPECT_LT(a.anytime[i].cost, a.anytime[i - 1].cost) << i;
    EXPECT_GE(a.anytime[i].iteration, a.anytime[i - 1].iteration) << i;
  }
  const PlannerResult b = FmtPff(o).Solve(s->problem(), Limit(1000));
  ExpectSamePlan(a, b);
  ASSERT_TRUE(b.refinement.has_value());
  EXPECT_EQ(b.refinement->cost_after, f.cost_after);
  EXPECT_EQ(b.refinement->cost_before, f.cost_before);
  ASSERT_EQ(b.refinement->trajectory.size(), f.trajectory.size());
  for (int i = 0; i < f.trajectory.size(); ++i) {
    EXPECT_EQ(b.refinement->trajectory.t[i], f.trajectory.t[i]);
    EXPECT_EQ(b.refinement->trajectory.x[i], f.trajectory.x[i]);
  }
  ASSERT_EQ(a.anytime.size(), b.anytime.size());
  for (size_t i = 0; i < a.anytime.size(); ++i) EXPECT_EQ(a.anytime[i].cost, b.anytime[i].cost);
}

// Without a checker the refinement uses the planner's own (with its
// margin): conservative, so the result still passes the exact check.
TEST_P(FmtPffTest, RefinementWithThePlannersCheckerPassesTheExactCheck) {
  auto s = Setup();
  FmtPffOptions o = Options(1000, 1);
  o.refine = true;
  const PlannerResult r = FmtPff(o).Solve(s->problem(), {});
  ASSERT_EQ(r.status, PlannerStatus::kSolved) << r.message;
  ASSERT_TRUE(r.refinement.has_value());
  EXPECT_LE(r.refinement->cost_after, r.cost);
  const absl::Status check = CheckSolution(s->problem(), s->exact_checker(),
                                           r.refinement->trajectory, r.refinement->cost_after);
  EXPECT_TRUE(check.ok()) << check;
}

// Deviation 7: under a time limit, on an open world the direct edge start
// -> goal is the first logged solution (before any FMT expansion) and
// bounds the batches; the result passes the check and is never costlier.
// Without a time limit (a fixed-n run) it is not tried.
TEST(FmtPffDirect, OpenWorldLogsTheDirectEdgeFirst) {
  auto s = LoadPlanningSetup("planning/testdata/di_open.json", {}).value();
  FmtPffOptions o = Options(250, 1);
  o.max_samples = 500;
  const PlannerResult a = FmtPff(o).Solve(s->problem(), Limit(1000));
  ExpectChecked(*s, a);
  EXPECT_EQ(a.anytime.front().iteration, 0) << "logged before the first expansion";
  EXPECT_LE(a.cost, a.anytime.front().cost);
  FmtPffOptions off = o;
  off.direct_first = false;
  const PlannerResult b = FmtPff(off).Solve(s->problem(), Limit(1000));
  ExpectChecked(*s, b);
  EXPECT_GT(b.anytime.front().iteration, 0);
  EXPECT_LE(a.cost, b.cost);
  const PlannerResult fixed = FmtPff(Options(250, 1)).Solve(s->problem(), {});
  ASSERT_TRUE(fixed.solved()) << fixed.message;
  EXPECT_GT(fixed.anytime.front().iteration, 0) << "fixed n: no direct edge";
}

INSTANTIATE_TEST_SUITE_P(Shipped, FmtPffTest, testing::Values("di_forest", "di_walls"));

TEST(FmtPffOptions, BadOptionsNameTheField) {
  FmtPffOptions o;
  o.radius_floor = -1;
  EXPECT_NE(o.Validate().message().find("fmt_pff.radius_floor"), std::string::npos);
  o = FmtPffOptions{};
  o.rewire_radius = 0;
  EXPECT_NE(o.Validate().message().find("fmt_pff.rewire_radius"), std::string::npos);
  o = FmtPffOptions{};
  o.max_samples = 10;
  EXPECT_NE(o.Validate().message().find("fmt_pff.max_samples"), std::string::npos);
  o = FmtPffOptions{};
  o.fmt = FmtStarOptions::Full();
  EXPECT_NE(o.Validate().message().find("sample_space"), std::string::npos);
  o = FmtPffOptions{};
  o.refine = true;
  o.refine_options.retries = -1;
  EXPECT_NE(o.Validate().message().find("fmt_pff.refine_options"), std::string::npos);
  o = FmtPffOptions{};
  o.first_report_wait = -1;
  EXPECT_NE(o.Validate().message().find("fmt_pff.first_report_wait"), std::string::npos);
  o = FmtPffOptions{};
  o.descent.max_sweeps = 0;
  EXPECT_NE(o.Validate().message().find("fmt_pff.descent: velocity_descent.max_sweeps"),
            std::string::npos);
  EXPECT_TRUE(FmtPffOptions{}.Validate().ok());
}

}  // namespace
}  // namespace kinoplan
