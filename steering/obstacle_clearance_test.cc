#include "steering/obstacle_clearance.h"

#include <cmath>
#include <random>
#include <vector>

#include "collision/inflated_obstacle.h"
#include "dynamics/double_integrator.h"
#include "dynamics/kinematic_car.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

constexpr int kIntervals = 10;

std::vector<char> All() { return std::vector<char>(2 * kIntervals + 1, 1); }

// A random (x, u, tf) with the position at least 0.2 m outside `o`.
std::vector<double> RandomPoint(const System& s, const InflatedObstacle& o, std::mt19937* rng) {
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  const int P = s.state_dim() + s.control_dim();
  std::vector<double> v(P + 1);
  do {
    for (double& e : v) e = d(*rng);
  } while (o.SignedDistance({v[s.position_indices()[0]], v[s.position_indices()[1]]}).value <
           0.2);
  v[P] = 4.0 + std::abs(v[P]);  // tf
  return v;
}

// Jacobian and Hessian against central differences of Evaluate / Jacobian.
void CheckDerivatives(const System& s, const InflatedObstacle& o, bool chord, uint64_t seed) {
  const ObstacleClearance c(s, o, 0.03, kIntervals, chord, All());
  const int V = static_cast<int>(c.variables().size());
  ASSERT_EQ(V, s.state_dim() + s.control_dim() + 1);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<double> v = RandomPoint(s, o, &rng);
    std::vector<double> J(V), H(V * V);
    const double w = 0.7;
    c.Jacobian(0, v.data(), J.data());
    c.WeightedHessian(0, v.data(), &w, H.data());
    const double h = 1e-6;
    for (int i = 0; i < V; ++i) {
      std::vector<double> p = v, m = v;
      p[i] += h;
      m[i] -= h;
      double gp, gm;
      c.Evaluate(0, p.data(), &gp);
      c.Evaluate(0, m.data(), &gm);
      EXPECT_NEAR(J[i], (gp - gm) / (2 * h), 1e-6) << "dg/dv" << i << " trial " << trial;
      std::vector<double> Jp(V), Jm(V);
      c.Jacobian(0, p.data(), Jp.data());
      c.Jacobian(0, m.data(), Jm.data());
      for (int j = 0; j < V; ++j) {
        EXPECT_NEAR(H[j * V + i], w * (Jp[j] - Jm[j]) / (2 * h), 1e-5)
            << "d2g/dv" << j << "dv" << i << " trial " << trial;
        EXPECT_EQ(H[j * V + i], H[i * V + j]);
      }
    }
  }
}

TEST(ObstacleClearanceTest, DerivativesMatchFiniteDifferences) {
  DoubleIntegrator2D di;
  KinematicCar car;
  const InflatedObstacle disc = InflatedObstacle::Disc({0.5, -0.4}, 0.8);
  // A rounded box: points land in face and corner regions.
  const InflatedObstacle box = InflatedObstacle::RoundedBox({-0.5, -1.0}, {0.7, 0.4}, 0.25);
  const InflatedObstacle sharp = InflatedObstacle::RoundedBox({-0.5, -1.0}, {0.7, 0.4}, 0.0);
  uint64_t seed = 1;
  for (const System* s : {static_cast<const System*>(&di), static_cast<const System*>(&car)}) {
    for (const InflatedObstacle* o : {&disc, &box, &sharp}) {
      for (bool chord : {false, true}) CheckDerivatives(*s, *o, chord, seed++);
    }
  }
}

TEST(ObstacleClearanceTest, ValueIsTheDistanceLessTheChordMargin) {
  KinematicCar car;  // |dp/dt| = |v|
  const InflatedObstacle disc = InflatedObstacle::Disc({0.0, 0.0}, 1.0);
  const ObstacleClearance c(car, disc, 0.03, kIntervals, true, All());
  // x = (2, 0, heading 0.3, v = -1.5), u = (0.1, 0.2), tf = 6.
  const std::vector<double> v = {2.0, 0.0, 0.3, -1.5, 0.1, 0.2, 6.0};
  double g;
  c.Evaluate(0, v.data(), &g);
  EXPECT_NEAR(g, 1.0 - c.Margin(1.5, 6.0), 1e-15);
  // The chord between two points s = 1.5 * 6 / 20 apart, both 1 + M from the
  // centre, passes 1 + 0.03 from it.
  const double s = 1.5 * 6.0 / (2 * kIntervals), R = 1.0 + c.Margin(1.5, 6.0);
  EXPECT_NEAR(std::sqrt(R * R - 0.25 * s * s), 1.03, 1e-12);
  // Without the chord margin: the distance less the margin.
  const ObstacleClearance plain(car, disc, 0.03, kIntervals, false, All());
  plain.Evaluate(0, v.data(), &g);
  EXPECT_NEAR(g, 1.0 - 0.03, 1e-15);
  // A box: the signed distance less the margin (x = 2 is 1.3 beyond hi.x).
  const InflatedObstacle box = InflatedObstacle::RoundedBox({-1.0, -1.0}, {0.7, 1.0}, 0.1);
  const ObstacleClearance b(car, box, 0.03, kIntervals, true, All());
  b.Evaluate(0, v.data(), &g);
  EXPECT_NEAR(g, 1.3 - 0.1 - b.Margin(1.5, 6.0), 1e-14);
  EXPECT_EQ(plain.Margin(1.5, 6.0), 0.03);
}

TEST(ObstacleClearanceTest, ImposedWhereAsked) {
  DoubleIntegrator2D di;
  const InflatedObstacle disc = InflatedObstacle::Disc({0.0, 0.0}, 1.0);
  std::vector<char> imposed(2 * kIntervals + 1, 0);
  imposed[3] = 1;
  const ObstacleClearance c(di, disc, 0.03, kIntervals, true, imposed);
  for (int p = 0; p < 2 * kIntervals + 1; ++p) EXPECT_EQ(c.ImposedAt(p, 21), p == 3);
}

}  // namespace
}  // namespace kinoplan
