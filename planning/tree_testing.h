// Test-only helpers for the tree improvers (exact_rewire.h,
// velocity_descent.h): a solved Algorithm 1 tree, and the expectations every
// improved tree must meet (gtest).
//
//   PlannerResult r = PaperTree(setup->problem(), 500, /*seed=*/1);
//   ... improve r.tree ...
//   ExpectValidTreeAndPath(*setup, r);
#ifndef KINOPLAN_PLANNING_TREE_TESTING_H_
#define KINOPLAN_PLANNING_TREE_TESTING_H_

#include <cstdint>

#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/setup.h"

namespace kinoplan {

// fmt_pff_paper's Algorithm 1 (FmtStarOptions::Pff) with n samples, the
// given seed and radius 3 m, without a time limit.
PlannerResult PaperTree(const PlanningProblem& problem, int n, uint64_t seed);

// Every tree node's cost is its parent's plus its edge's (1e-9); every edge
// of the path to r.goal_node is valid (EdgeChecker at 0.01 s) and starts at
// its parent's state (1e-6); the path passes the independent CheckSolution
// with the setup's exact checker.
void ExpectValidTreeAndPath(const PlanningSetup& s, const PlannerResult& r);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_TREE_TESTING_H_
