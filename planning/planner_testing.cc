#include "planning/planner_testing.h"

#include "gtest/gtest.h"

namespace kinoplan {

void ExpectSamePlan(const PlannerResult& a, const PlannerResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.cost, b.cost);  // bit-identical
  ASSERT_EQ(a.tree.size(), b.tree.size());
  for (int i = 0; i < a.tree.size(); ++i) {
    EXPECT_EQ(a.tree.node(i).state, b.tree.node(i).state) << "node " << i;
    EXPECT_EQ(a.tree.node(i).parent, b.tree.node(i).parent) << "node " << i;
  }
  EXPECT_EQ(a.solution.t, b.solution.t);
  EXPECT_EQ(a.solution.x, b.solution.x);
}

}  // namespace kinoplan
