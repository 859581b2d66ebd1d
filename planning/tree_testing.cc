#include "planning/tree_testing.h"

#include "gtest/gtest.h"
#include "planning/edge_checker.h"
#include "planning/fmt_star.h"
#include "planning/solution_check.h"

namespace kinoplan {

PlannerResult PaperTree(const PlanningProblem& problem, int n, uint64_t seed) {
  FmtStarOptions o = FmtStarOptions::Pff();
  o.num_samples = n;
  o.seed = seed;
  o.radius = 3.0;
  return FmtStar(o).Solve(problem, Termination{});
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
    const Trajectory e = r.tree.EdgeTrajectory(v);  // FMT's tree keeps closed-form edges unsampled
    EXPECT_TRUE(edges.Valid(e)) << "path edge into node " << v;
    EXPECT_LE((e.x.front() - r.tree.node(n.parent).state).cwiseAbs().maxCoeff(), 1e-6);
  }
  const Trajectory path = r.tree.PathTo(r.goal_node);
  const absl::Status check =
      CheckSolution(problem, s.exact_checker(), path, r.tree.node(r.goal_node).cost);
  EXPECT_TRUE(check.ok()) << check;
}

}  // namespace kinoplan
