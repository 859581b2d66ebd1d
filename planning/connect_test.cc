// The shared connect step and parent ranking (connect.h): each outcome, in
// the documented order, with its counter, on the double integrator.
#include "planning/connect.h"

#include <memory>
#include <vector>

#include "gtest/gtest.h"
#include "planning/setup.h"

namespace kinoplan {
namespace {

class ConnectTest : public testing::Test {
 protected:
  ConnectTest() : p_(LoadPlanningSetup("data/scenarios/di_forest.json", {}).value()) {
    tree_.AddRoot(*p_->problem().system, p_->problem().start);  // (1, 1) at rest
  }
  std::unique_ptr<PlanningSetup> p_;
  Tree tree_;
  PlannerStats stats_;
  Edge edge_;
};

TEST_F(ConnectTest, PartialTargetConnects) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  const Eigen::Vector2d to(2, 1.5);
  ASSERT_EQ(connect.TryConnect(tree_.node(0), ConnectTarget::Partial(to), &edge_),
            ConnectOutcome::kConnected);
  EXPECT_LE((p_->problem().system->Position(edge_.end_state) - to).norm(), 1e-9);
  EXPECT_EQ(stats_.steer_calls, 1);
  EXPECT_EQ(stats_.edge_checks, 1);
  EXPECT_EQ(stats_.steer_failures + stats_.steer_rejected_error + stats_.edges_in_collision +
                stats_.edges_out_of_bounds,
            0);
}

TEST_F(ConnectTest, FullTargetEndsWithinTheNamedTolerance) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  StateVector to(4);
  to << 2.5, 1.5, 0.5, -0.2;
  ASSERT_EQ(connect.TryConnect(tree_.node(0), ConnectTarget::Full(to), &edge_),
            ConnectOutcome::kConnected);
  EXPECT_LE((edge_.end_state - to).cwiseAbs().maxCoeff(), kFullSteerTolerance);
}

TEST_F(ConnectTest, GoalTargetMustEndInTheGoalRegion) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  // Reached exactly, but (2, 1.5) is far from the goal (19, 19).
  EXPECT_EQ(connect.TryConnect(tree_.node(0), ConnectTarget::Partial({2, 1.5}, /*goal=*/true),
                               &edge_),
            ConnectOutcome::kMissedTarget);
  EXPECT_EQ(stats_.steer_rejected_error, 1);
  EXPECT_EQ(stats_.edge_checks, 0);  // rejected before the edge check
}

TEST_F(ConnectTest, CostBoundIsCheckedBeforeTheEdgeCheck) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  const ConnectTarget target = ConnectTarget::Partial({2, 1.5});
  EXPECT_EQ(connect.TryConnect(tree_.node(0), target, &edge_, /*cost_below=*/0.0),
            ConnectOutcome::kNotCheaper);
  EXPECT_EQ(stats_.steer_calls, 1);
  EXPECT_EQ(stats_.edge_checks, 0);
  EXPECT_EQ(connect.TryConnect(tree_.node(0), target, &edge_, edge_.cost + 1e-6),
            ConnectOutcome::kConnected);
}

TEST_F(ConnectTest, EdgeIntoAnObstacleIsInCollision) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  // The centre of the circle of radius 1.2 at (4, 4).
  EXPECT_EQ(connect.TryConnect(tree_.node(0), ConnectTarget::Partial({4, 4}), &edge_),
            ConnectOutcome::kInCollision);
  EXPECT_EQ(stats_.edge_checks, 1);
  EXPECT_EQ(stats_.edges_in_collision, 1);
}

TEST_F(ConnectTest, RankingAddsCostToComeAndKeepsTiesInOrder) {
  Connector connect(p_->problem(), 0.3, 0.01, &stats_);
  ASSERT_EQ(connect.TryConnect(tree_.node(0), ConnectTarget::Partial({2, 1.5}), &edge_),
            ConnectOutcome::kConnected);
  const int a = tree_.AddChild(*p_->problem().system, 0, std::move(edge_));
  ParentRanking parents(4);
  const Eigen::Vector2d to(3, 3);
  const std::vector<int> nodes = {a, 0, a, 0};
  parents.Rank(tree_, nodes, ConnectTarget::Partial(to), &connect);
  EXPECT_EQ(stats_.segcost_batches, 1);
  EXPECT_EQ(stats_.segcost_evaluations, 4);
  ASSERT_EQ(parents.size(), 4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(parents.node(j), nodes[j]);
    EXPECT_EQ(parents.total(j),
              tree_.node(nodes[j]).cost +
                  p_->steering().SegCostPartial(tree_.node(nodes[j]).state, to));
  }
  const bool root_first = parents.total(1) < parents.total(0);
  EXPECT_EQ(parents.Best(), root_first ? 1 : 0);
  EXPECT_EQ(parents.Sorted(),
            root_first ? (std::vector<int>{1, 3, 0, 2}) : (std::vector<int>{0, 2, 1, 3}));
  // A full target: one SegCostFull per candidate, no batch.
  StateVector full(4);
  full << 3, 3, 0, 0;
  parents.Rank(tree_, {0}, ConnectTarget::Full(full), &connect);
  EXPECT_EQ(stats_.segcost_batches, 1);
  EXPECT_EQ(stats_.segcost_evaluations, 5);
  EXPECT_EQ(parents.total(0), p_->steering().SegCostFull(tree_.node(0).state, full));
}

}  // namespace
}  // namespace kinoplan
