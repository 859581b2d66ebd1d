#include "planning/tree.h"

#include "gtest/gtest.h"
#include "planning/setup.h"

namespace kinoplan {
namespace {

StateVector S(double px, double py, double vx, double vy) {
  StateVector x(4);
  x << px, py, vx, vy;
  return x;
}

TEST(Tree, CostsPathsAndRewiring) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  const System& sys = p->system();
  Steering& steer = p->steering();
  Tree tree;
  const int root = tree.AddRoot(sys, S(1, 1, 0, 0));
  Edge e1, e2, e3;
  ASSERT_TRUE(steer.SteerPartial(tree.node(root).state, {3, 1}, &e1));
  const int a = tree.AddChild(sys, root, e1);
  ASSERT_TRUE(steer.SteerPartial(tree.node(a).state, {3, 3}, &e2));
  const int b = tree.AddChild(sys, a, e2);
  EXPECT_EQ(tree.node(b).state, e2.end_state);
  EXPECT_EQ(tree.node(b).position, Eigen::Vector2d(3, 3));
  EXPECT_DOUBLE_EQ(tree.node(b).cost, e1.cost + e2.cost);
  EXPECT_EQ(tree.PathNodes(b), (std::vector<int>{0, a, b}));
  EXPECT_TRUE(tree.PathTo(root).empty());

  const Trajectory path = tree.PathTo(b);
  ASSERT_TRUE(ValidateTrajectory(sys, path).ok());
  EXPECT_EQ(path.x.front(), tree.node(root).state);
  EXPECT_EQ(path.x.back(), tree.node(b).state);
  EXPECT_NEAR(path.t.back(), e1.duration + e2.duration, 1e-12);
  EXPECT_NEAR(TrajectoryCost(p->problem().cost, path), tree.node(b).cost, 1e-9);
  for (int i = 0; i + 1 < path.size(); ++i) EXPECT_LE(path.t[i + 1] - path.t[i], 0.05 + 1e-12);
  // The PFF control jumps at the boundary (it ends at zero, restarts non-zero):
  // the boundary sample appears twice, same t and x, controls before/after.
  int duplicates = 0;
  for (int i = 0; i + 1 < path.size(); ++i) {
    if (path.t[i + 1] == path.t[i]) {
      ++duplicates;
      EXPECT_EQ(path.x[i], path.x[i + 1]);
      EXPECT_NEAR(path.t[i], e1.duration, 1e-12);
      EXPECT_NE(path.u[i], path.u[i + 1]);
    }
  }
  EXPECT_EQ(duplicates, 1);

  // Rewire b's parent a directly under a new node c with an exact TPBVP edge;
  // b's cost follows (subtree propagation).
  ASSERT_TRUE(steer.SteerPartial(tree.node(root).state, {2, 0.5}, &e3));
  const int c = tree.AddChild(sys, root, e3);
  Edge to_a;
  ASSERT_TRUE(steer.SteerFull(tree.node(c).state, tree.node(a).state, &to_a));
  const double b_before = tree.node(b).cost;
  const double delta = (tree.node(c).cost + to_a.cost) - tree.node(a).cost;
  tree.Reparent(sys, a, c, to_a);
  EXPECT_EQ(tree.node(a).parent, c);
  EXPECT_EQ(tree.node(root).children, (std::vector<int>{c}));
  EXPECT_NEAR(tree.node(b).cost, b_before + delta, 1e-12);
  EXPECT_EQ(tree.PathNodes(b), (std::vector<int>{0, c, a, b}));
  EXPECT_TRUE(tree.IsAncestor(c, b));
  EXPECT_FALSE(tree.IsAncestor(b, c));
  const Trajectory rewired = tree.PathTo(b);
  ASSERT_TRUE(ValidateTrajectory(sys, rewired).ok());
  EXPECT_NEAR(TrajectoryCost(p->problem().cost, rewired), tree.node(b).cost, 1e-9);

  // A goal leaf moves to a new parent with a new end state.
  Edge g;
  ASSERT_TRUE(steer.SteerPartial(tree.node(c).state, {3, 3.1}, &g));
  tree.MoveLeaf(sys, b, c, g);
  EXPECT_EQ(tree.node(b).state, g.end_state);
  EXPECT_DOUBLE_EQ(tree.node(b).cost, tree.node(c).cost + g.cost);
  EXPECT_TRUE(tree.node(a).children.empty());
}

// Equal bit for bit (operator== on doubles), not merely close.
void ExpectSameSamples(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.t[i], b.t[i]) << i;
    EXPECT_EQ(a.x[i], b.x[i]) << i;
    EXPECT_EQ(a.u[i], b.u[i]) << i;
  }
}

TEST(Tree, UnsampledEdgesGiveTheSteeredSamples) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  const System& sys = p->system();
  Steering& steer = p->steering();
  Tree sampled, unsampled;
  sampled.AddRoot(sys, S(1, 1, 0.5, -0.2));
  unsampled.AddRoot(sys, S(1, 1, 0.5, -0.2));
  // One reused scratch edge, as a planner's loop has it: PFF, then a full
  // TPBVP from the new node.
  Edge scratch;
  ASSERT_TRUE(steer.SteerPartial(sampled.node(0).state, {4, 2}, &scratch));
  ASSERT_TRUE(scratch.sampler.has_value());
  const int a = sampled.AddChild(sys, 0, scratch);
  EXPECT_EQ(unsampled.AddChildUnsampled(sys, 0, scratch), a);
  EXPECT_TRUE(unsampled.node(a).edge.trajectory.empty());
  EXPECT_FALSE(scratch.trajectory.empty());  // the caller's edge is left as it was
  ASSERT_TRUE(steer.SteerFull(sampled.node(a).state, S(6, 5, -0.3, 1.0), &scratch));
  const int b = sampled.AddChild(sys, a, scratch);
  EXPECT_EQ(unsampled.AddChildUnsampled(sys, a, scratch), b);

  for (int v : {a, b}) {
    EXPECT_EQ(unsampled.node(v).state, sampled.node(v).state);
    EXPECT_EQ(unsampled.node(v).cost, sampled.node(v).cost);
    ExpectSameSamples(unsampled.EdgeTrajectory(v), sampled.node(v).edge.trajectory);
    ExpectSameSamples(sampled.EdgeTrajectory(v), sampled.node(v).edge.trajectory);
  }
  ExpectSameSamples(unsampled.PathTo(b), sampled.PathTo(b));
  EXPECT_NEAR(TrajectoryCost(p->problem().cost, unsampled.EdgeTrajectory(b)),
              unsampled.node(b).edge.cost, 1e-9);
}

TEST(TreeDeathTest, RefusesCyclesAndDetachedEdges) {
  auto p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  const System& sys = p->system();
  Tree tree;
  tree.AddRoot(sys, S(1, 1, 0, 0));
  Edge e;
  ASSERT_TRUE(p->steering().SteerPartial(S(5, 5, 0, 0), {6, 6}, &e));
  EXPECT_DEATH(tree.AddChild(sys, 0, e), "starts");
  EXPECT_DEATH(tree.AddChildUnsampled(sys, 0, e), "starts");
  Edge no_sampler;
  ASSERT_TRUE(p->steering().SteerPartial(tree.node(0).state, {3, 1}, &no_sampler));
  no_sampler.sampler = EdgeSampler();
  EXPECT_DEATH(tree.AddChildUnsampled(sys, 0, no_sampler), "needs its sampler");
  Edge ok1, ok2;
  ASSERT_TRUE(p->steering().SteerPartial(tree.node(0).state, {2, 1}, &ok1));
  const int a = tree.AddChild(sys, 0, ok1);
  ASSERT_TRUE(p->steering().SteerPartial(tree.node(a).state, {2, 2}, &ok2));
  const int b = tree.AddChild(sys, a, ok2);
  Edge back;
  ASSERT_TRUE(p->steering().SteerFull(tree.node(b).state, tree.node(a).state, &back));
  EXPECT_DEATH(tree.Reparent(sys, a, b, back), "cycle");
}

}  // namespace
}  // namespace kinoplan
