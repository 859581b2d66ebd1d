// The velocity descent (fmt_pff.h's deviation 8) on solved fmt_pff_paper
// trees: never costlier, the path's positions kept, every edge of the new
// path valid and continuous, the tree's costs true, the solution passing the
// independent CheckSolution, the rest of the tree untouched; strictly
// cheaper on di_forest; on an open world run to convergence, no velocity
// step at any path node lowers the path's true cost (a local minimum over
// the velocities); an expired deadline leaves the tree as it was; bad
// options are named.
#include "planning/velocity_descent.h"

#include <limits>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "planning/connect.h"
#include "planning/edge_checker.h"
#include "planning/fmt_star.h"
#include "planning/goal_region.h"
#include "planning/sample_set.h"
#include "planning/setup.h"
#include "planning/solution_check.h"
#include "planning/tree_testing.h"

namespace kinoplan {
namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

struct Descended {
  VelocityDescentOutcome outcome;
  double before = 0.0;
  PlannerResult result;
};

Descended Descend(const PlanningSetup& s, PlannerResult r, const VelocityDescentOptions& o,
                  double limit_s = kNoLimit) {
  const PlanningProblem& problem = s.problem();
  Descended out;
  out.before = r.tree.node(r.goal_node).cost;
  SampleSet goal_set(problem, *GoalTarget(problem));
  Connector connect(problem, 0.3, 0.01, &r.stats);
  const internal::Deadline deadline(limit_s);
  out.outcome = DescendPathVelocities(problem, goal_set.Target(SampleSet::kGoal), o, deadline,
                                      &connect, &r.tree, r.goal_node);
  out.result = std::move(r);
  return out;
}

// The positions of the path's nodes (goal leaf excluded: its edge ends
// anywhere in the goal region).
std::vector<Eigen::Vector2d> PathPositions(const PlannerResult& r) {
  std::vector<Eigen::Vector2d> p;
  const std::vector<int> nodes = r.tree.PathNodes(r.goal_node);
  for (size_t i = 0; i + 1 < nodes.size(); ++i) p.push_back(r.tree.node(nodes[i]).position);
  return p;
}

class VelocityDescentTest : public testing::TestWithParam<std::string> {};

TEST_P(VelocityDescentTest, NeverCostlierPositionsKeptValidOldNodesUntouched) {
  auto s = LoadPlanningSetup("data/scenarios/" + GetParam() + ".json", {}).value();
  for (uint64_t seed : {1, 2, 3}) {
    PlannerResult r = PaperTree(s->problem(), 300, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    const Tree before = r.tree;
    const std::vector<Eigen::Vector2d> positions = PathPositions(r);
    const Descended d = Descend(*s, std::move(r), VelocityDescentOptions{});
    EXPECT_FALSE(d.outcome.timed_out);
    EXPECT_LE(d.outcome.cost, d.before);
    EXPECT_EQ(d.outcome.cost, d.result.tree.node(d.result.goal_node).cost);
    EXPECT_EQ(d.outcome.improved, d.outcome.cost < d.before);
    EXPECT_EQ(d.result.tree.size(), before.size() + d.outcome.added);
    ExpectValidTreeAndPath(*s, d.result);
    const std::vector<Eigen::Vector2d> after = PathPositions(d.result);
    ASSERT_EQ(after.size(), positions.size());
    for (size_t i = 0; i < after.size(); ++i) {
      EXPECT_LE((after[i] - positions[i]).norm(), 1e-9) << "path node " << i;
    }
    // The old nodes keep their states, parents and costs (their subtrees
    // are not the path's business); only the goal leaf moves.
    for (int i = 0; i < before.size(); ++i) {
      if (i == d.result.goal_node) continue;
      EXPECT_EQ(d.result.tree.node(i).state, before.node(i).state) << i;
      EXPECT_EQ(d.result.tree.node(i).parent, before.node(i).parent) << i;
      EXPECT_EQ(d.result.tree.node(i).cost, before.node(i).cost) << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, VelocityDescentTest, testing::Values("di_forest", "di_walls"));

// di_forest: Algorithm 1's states carry the speed best for each edge alone;
// moving them lowers the path's cost (measured: 3 of 3 seeds, 3-9 %).
TEST(VelocityDescent, ForestStrictlyCheaper) {
  auto s = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  int cheaper = 0;
  for (uint64_t seed : {1, 2, 3}) {
    PlannerResult r = PaperTree(s->problem(), 300, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    const Descended d = Descend(*s, std::move(r), VelocityDescentOptions{});
    if (d.outcome.cost < d.before * (1 - 1e-2)) ++cheaper;
    EXPECT_GT(d.outcome.moved, 0) << seed;
  }
  EXPECT_GE(cheaper, 2);
}

// Without obstacles every TPBVP edge is feasible: run to convergence, the
// path's velocities are a local minimum of its true cost (the steered
// edges' costs): no step of 0.1 m/s in any of 8 directions at any node
// lowers it by more than 1e-6 relative.
TEST(VelocityDescent, OpenWorldConvergesToALocalMinimum) {
  auto s = LoadPlanningSetup("planning/testdata/di_open.json", {}).value();
  PlannerResult r = PaperTree(s->problem(), 300, 1);
  ASSERT_TRUE(r.solved()) << r.message;
  VelocityDescentOptions o;
  o.max_sweeps = 200;
  o.min_gain = 0.0;
  o.min_step = 1e-4;
  o.max_iterations = 200;
  const Descended d = Descend(*s, std::move(r), o);
  ASSERT_TRUE(d.outcome.improved);
  ExpectValidTreeAndPath(*s, d.result);
  const Tree& tree = d.result.tree;
  const std::vector<int> nodes = tree.PathNodes(d.result.goal_node);
  ASSERT_GE(nodes.size(), 3u);
  Steering& steer = s->steering();
  const Eigen::Vector2d goal = *GoalTarget(s->problem());
  // True cost of the path with node k's velocity replaced by v.
  auto path_cost = [&](size_t k, const Eigen::Vector2d& v) {
    std::vector<StateVector> x;
    for (size_t i = 0; i + 1 < nodes.size(); ++i) x.push_back(tree.node(nodes[i]).state);
    x[k].tail<2>() = v;
    double c = 0;
    Edge e;
    for (size_t i = 0; i + 1 < x.size(); ++i) {
      if (!steer.SteerFull(x[i], x[i + 1], &e)) return kNoLimit;
      c += e.cost;
    }
    if (!steer.SteerPartial(x.back(), goal, &e)) return kNoLimit;
    return c + e.cost;
  };
  const double at = tree.node(d.result.goal_node).cost;
  for (size_t k = 1; k + 1 < nodes.size(); ++k) {
    const Eigen::Vector2d v = tree.node(nodes[k]).state.tail<2>();
    EXPECT_NEAR(path_cost(k, v), at, 1e-9 * at);
    for (int dir = 0; dir < 8; ++dir) {
      const double a = dir * M_PI / 4;
      const Eigen::Vector2d w = v + 0.1 * Eigen::Vector2d(std::cos(a), std::sin(a));
      EXPECT_GE(path_cost(k, w), at * (1 - 1e-6)) << "node " << k << " direction " << dir;
    }
  }
}

TEST(VelocityDescent, ExpiredDeadlineLeavesTheTree) {
  auto s = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  PlannerResult r = PaperTree(s->problem(), 300, 1);
  ASSERT_TRUE(r.solved()) << r.message;
  const Tree before = r.tree;
  const Descended d = Descend(*s, std::move(r), VelocityDescentOptions{}, /*limit_s=*/-1.0);
  EXPECT_TRUE(d.outcome.timed_out);
  EXPECT_FALSE(d.outcome.improved);
  EXPECT_EQ(d.outcome.cost, d.before);
  ASSERT_EQ(d.result.tree.size(), before.size());
  for (int i = 0; i < before.size(); ++i) {
    EXPECT_EQ(d.result.tree.node(i).state, before.node(i).state);
    EXPECT_EQ(d.result.tree.node(i).parent, before.node(i).parent);
  }
}

TEST(VelocityDescent, BadOptionsNamed) {
  VelocityDescentOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.max_sweeps = 0;
  EXPECT_NE(o.Validate().message().find("max_sweeps"), std::string::npos);
  o = VelocityDescentOptions();
  o.min_step = 0;
  EXPECT_NE(o.Validate().message().find("min_step"), std::string::npos);
  o = VelocityDescentOptions();
  o.min_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(o.Validate().message().find("min_gain"), std::string::npos);
  o = VelocityDescentOptions();
  o.backtracks = -1;
  EXPECT_NE(o.Validate().message().find("backtracks"), std::string::npos);
}

}  // namespace
}  // namespace kinoplan
