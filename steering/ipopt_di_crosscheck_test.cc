// Cross-check of two independent solvers: on random boundary conditions of
// the (unbounded) 2-D double integrator, the Ipopt collocation's PFF and
// full-TPBVP costs and arrival times agree with the closed forms of
// //steering:double_integrator_steering.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "dynamics/double_integrator.h"
#include "dynamics/trajectory.h"
#include "gtest/gtest.h"
#include "steering/double_integrator_steering.h"
#include "steering/ipopt_collocation.h"

namespace kinoplan {
namespace {

class IpoptDiCrossCheckTest : public ::testing::TestWithParam<double> {};

TEST_P(IpoptDiCrossCheckTest, CostsAgreeWithTheClosedForms) {
  DoubleIntegrator2D di;
  const RunningCost cost{GetParam(), (ControlVector(2) << 1.0, 2.0).finished()};
  DoubleIntegrator2DSteering closed(di, cost);
  auto solver = IpoptCollocation::Create(di, cost);
  ASSERT_TRUE(solver.ok()) << solver.status();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> p(-3, 3), v(-1, 1);
  double worst = 0;  // largest relative cost difference
  for (int trial = 0; trial < 10; ++trial) {
    StateVector from(4), to(4);
    from << p(rng), p(rng), v(rng), v(rng);
    to << p(rng), p(rng), v(rng), v(rng);
    SCOPED_TRACE(::testing::Message() << "from " << from.transpose() << " to " << to.transpose());

    double t_pff = 0, t_full = 0;
    const double j_pff = closed.SegCostPartial(from, to.head<2>(), &t_pff);
    const double j_full = closed.SegCostFull(from, to, &t_full);
    ASSERT_TRUE(std::isfinite(j_pff) && std::isfinite(j_full));

    absl::StatusOr<CollocationResult> pff =
        (*solver)->Solve(CollocationProblem::Partial(di, from, to.head<2>()));
    ASSERT_TRUE(pff.ok() && pff->ok()) << (pff.ok() ? pff->message : pff.status().ToString());
    EXPECT_NEAR(pff->cost, j_pff, 0.01 * j_pff);
    EXPECT_NEAR(pff->tf, t_pff, 0.01 * t_pff);
    EXPECT_LT(pff->end_error, 1e-6);

    absl::StatusOr<CollocationResult> full =
        (*solver)->Solve(CollocationProblem::Full(di, from, to));
    ASSERT_TRUE(full.ok() && full->ok()) << (full.ok() ? full->message : full.status().ToString());
    EXPECT_NEAR(full->cost, j_full, 0.01 * j_full);
    EXPECT_NEAR(full->tf, t_full, 0.01 * t_full);
    EXPECT_LT(full->end_error, 1e-6);
    // Fixing more of the end state cannot make it cheaper.
    EXPECT_GE(full->cost, pff->cost - 1e-9);
    worst = std::max({worst, std::abs(pff->cost - j_pff) / j_pff,
                      std::abs(full->cost - j_full) / j_full});
  }
  // The optimal control is linear in t, which the first-order hold and
  // Hermite-Simpson represent exactly: the agreement is far inside 1%.
  std::cout << "largest relative cost difference: " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(TimeWeights, IpoptDiCrossCheckTest, ::testing::Values(1.0, 0.3));

}  // namespace
}  // namespace kinoplan
