// The exact rewire pass on solved fmt_pff_paper trees: never costlier than
// the tree's own solution, every edge of the new path valid (EdgeChecker)
// and continuous, the tree's costs still true, and the rewired solution
// passing the independent CheckSolution; on an open world strictly better
// than Algorithm 1's tree; a bound below every path leaves the tree as it was;
// through states (fmt_pff.h's deviation 5) never costlier, and strictly
// cheaper on di_forest.
#include "planning/exact_rewire.h"

#include <limits>
#include <string>

#include "gtest/gtest.h"
#include "planning/connect.h"
#include "planning/edge_checker.h"
#include "planning/fmt_star.h"
#include "planning/goal_region.h"
#include "planning/sample_set.h"
#include "planning/setup.h"
#include "planning/solution_check.h"

namespace kinoplan {
namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

PlannerResult PaperTree(const PlanningProblem& problem, int n, uint64_t seed) {
  FmtStarOptions o = FmtStarOptions::Pff();
  o.num_samples = n;
  o.seed = seed;
  o.radius = 3.0;
  return FmtStar(o).Solve(problem, Termination{});
}

struct Rewired {
  ExactRewireOutcome outcome;
  double before = 0.0;
  PlannerResult result;
};

Rewired Rewire(const PlanningSetup& s, PlannerResult r, double bound_factor,
               bool path_only = false, bool through_states = false) {
  const PlanningProblem& problem = s.problem();
  Rewired out;
  out.before = r.tree.node(r.goal_node).cost;
  SampleSet goal_set(problem, *GoalTarget(problem));
  Connector connect(problem, 0.3, 0.01, &r.stats);
  const internal::Deadline deadline(kNoLimit);
  out.outcome = ExactRewire(problem, goal_set.Target(SampleSet::kGoal), 8.0,
                            out.before * bound_factor, deadline, &connect, &r.stats, &r.tree,
                            r.goal_node, path_only, through_states);
  out.result = std::move(r);
  return out;
}

void ExpectValidTreeAndPath(const PlanningSetup& s, const PlannerResult& r) {
  const PlanningProblem& problem = s.problem();
  for (int i = 1; i < r.tree.size(); ++i) {
    const TreeNode& n = r.tree.node(i);
    ASSERT_NEAR(n.cost, r.tree.node(n.parent).cost + n.edge.cost, 1e-9 * (1 + n.cost)) << i;
  }
  EdgeChecker edges(*problem.system, *problem.collision, 0.01);
  for (int v : r.tree.PathNodes(r.goal_node)) {
    if (v == 0) continue;
    const TreeNode& n = r.tree.node(v);
    const Trajectory e = r.tree.EdgeTrajectory(v);
    EXPECT_TRUE(edges.Valid(e)) << "path edge into node " << v;
    EXPECT_LE((e.x.front() - r.tree.node(n.parent).state).cwiseAbs().maxCoeff(), 1e-6);
  }
  const Trajectory path = r.tree.PathTo(r.goal_node);
  const absl::Status check =
      CheckSolution(problem, s.exact_checker(), path, r.tree.node(r.goal_node).cost);
  EXPECT_TRUE(check.ok()) << check;
}

class ExactRewireTest : public testing::TestWithParam<std::string> {};

TEST_P(ExactRewireTest, NeverCostlierEveryEdgeValidSolutionChecked) {
  auto s = LoadPlanningSetup("data/scenarios/" + GetParam() + ".json", {}).value();
  for (uint64_t seed : {1, 2}) {
    PlannerResult r = PaperTree(s->problem(), 500, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    const Rewired w = Rewire(*s, std::move(r), 1 + 1e-9);
    EXPECT_FALSE(w.outcome.timed_out);
    EXPECT_LE(w.outcome.cost, w.before);
    EXPECT_EQ(w.outcome.cost, w.result.tree.node(w.result.goal_node).cost);
    EXPECT_EQ(w.outcome.improved, w.outcome.cost < w.before);
    EXPECT_GT(w.outcome.settled, 0);
    ExpectValidTreeAndPath(*s, w.result);
  }
}

// The path-only pass: never costlier than the tree, valid, and never below
// the full pass (its graph is a subgraph of the full one); it settles
// only path nodes, so far fewer.
TEST_P(ExactRewireTest, PathOnlyBetweenTheTreeAndTheFullPass) {
  auto s = LoadPlanningSetup("data/scenarios/" + GetParam() + ".json", {}).value();
  for (uint64_t seed : {1, 2}) {
    PlannerResult r = PaperTree(s->problem(), 500, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    const int path_nodes = static_cast<int>(r.tree.PathNodes(r.goal_node).size());
    const Rewired full = Rewire(*s, r, 1 + 1e-9);
    const Rewired path = Rewire(*s, std::move(r), 1 + 1e-9, /*path_only=*/true);
    EXPECT_FALSE(path.outcome.timed_out);
    EXPECT_LE(path.outcome.cost, path.before);
    EXPECT_GE(path.outcome.cost, full.outcome.cost * (1 - 1e-9));
    EXPECT_LE(path.outcome.settled, path_nodes);
    EXPECT_EQ(path.outcome.cost, path.result.tree.node(path.result.goal_node).cost);
    ExpectValidTreeAndPath(*s, path.result);
  }
}

// Through states: the graph gains vertices, so never costlier than the pass
// without them, every edge valid and the solution checked; the tree gains a
// node for each through state on the found path only (at most the path's
// nodes); full and path-only passes alike.
TEST_P(ExactRewireTest, ThroughStatesNeverCostlierValidTreeGrowsByPathStates) {
  auto s = LoadPlanningSetup("data/scenarios/" + GetParam() + ".json", {}).value();
  for (uint64_t seed : {1, 2}) {
    PlannerResult r = PaperTree(s->problem(), 500, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    for (bool path_only : {false, true}) {
      const Rewired plain = Rewire(*s, r, 1 + 1e-9, path_only);
      const Rewired through = Rewire(*s, r, 1 + 1e-9, path_only, /*through_states=*/true);
      EXPECT_FALSE(through.outcome.timed_out);
      EXPECT_LE(through.outcome.cost, plain.outcome.cost * (1 + 1e-9)) << path_only;
      EXPECT_EQ(through.outcome.cost, through.result.tree.node(through.result.goal_node).cost);
      const int added = through.result.tree.size() - r.tree.size();
      EXPECT_GE(added, 0);
      EXPECT_LE(added, static_cast<int>(
                           through.result.tree.PathNodes(through.result.goal_node).size()));
      ExpectValidTreeAndPath(*s, through.result);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ExactRewireTest, testing::Values("di_forest", "di_walls"));

TEST(ExactRewire, OpenWorldBeatsTheTree) {
  auto s = LoadPlanningSetup("planning/testdata/di_open.json", {}).value();
  PlannerResult r = PaperTree(s->problem(), 300, 1);
  ASSERT_TRUE(r.solved()) << r.message;
  const Rewired w = Rewire(*s, std::move(r), 1 + 1e-9);
  EXPECT_TRUE(w.outcome.improved);
  EXPECT_LT(w.outcome.cost, w.before);
  EXPECT_GT(w.outcome.reparented, 0);
  ExpectValidTreeAndPath(*s, w.result);
  // Without obstacles the goal edge straight from the start is in the graph:
  // the optimum over the graph is at most the obstacle-free optimum from the root.
  const double direct = s->steering().SegCostPartial(s->problem().start, *GoalTarget(s->problem()));
  EXPECT_LE(w.outcome.cost, direct * (1 + 1e-9));
}

// di_forest: Algorithm 1's states carry the speed that is best for each
// edge alone; the through states let the rewired path keep its speed
// through the forest: never costlier, and strictly cheaper for at least one
// of the seeds (measured: seed 1 14.14 -> 12.61; seed 2 equal, 14.68).
TEST(ExactRewire, ForestThroughStatesBeatThePlainPass) {
  auto s = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  int cheaper = 0;
  for (uint64_t seed : {1, 2}) {
    PlannerResult r = PaperTree(s->problem(), 500, seed);
    ASSERT_TRUE(r.solved()) << r.message;
    const Rewired plain = Rewire(*s, r, 1 + 1e-9);
    const Rewired through = Rewire(*s, std::move(r), 1 + 1e-9, false, /*through_states=*/true);
    EXPECT_LE(through.outcome.cost, plain.outcome.cost * (1 + 1e-9)) << seed;
    if (through.outcome.cost < plain.outcome.cost * (1 - 1e-3)) ++cheaper;
  }
  EXPECT_GE(cheaper, 1);
}

TEST(ExactRewire, BoundBelowEveryPathLeavesTheTree) {
  auto s = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  PlannerResult r = PaperTree(s->problem(), 300, 1);
  ASSERT_TRUE(r.solved()) << r.message;
  const Tree before = r.tree;
  const Rewired w = Rewire(*s, std::move(r), 0.1);
  EXPECT_FALSE(w.outcome.improved);
  EXPECT_EQ(w.outcome.reparented, 0);
  EXPECT_EQ(w.outcome.cost, w.before);
  ASSERT_EQ(w.result.tree.size(), before.size());
  for (int i = 0; i < before.size(); ++i) {
    EXPECT_EQ(w.result.tree.node(i).parent, before.node(i).parent);
    EXPECT_EQ(w.result.tree.node(i).cost, before.node(i).cost);
  }
}

}  // namespace
}  // namespace kinoplan
