#include "planning/scenario_limits.h"

#include <cmath>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

TEST(ScenarioLimitsTest, DoubleIntegratorUnboundedWithoutLimits) {
  Scenario s;
  const Bounds b = DoubleIntegratorBoundsFromScenario(s);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isinf(b.state_upper[i]));
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(std::isinf(b.control_lower[i]));
}

TEST(ScenarioLimitsTest, DoubleIntegratorVelocityBoundsEachComponent) {
  Scenario s;
  s.velocity_limits = std::array<double, 2>{-1.5, 2.5};
  s.control_limits = {{-3, 3}, {-1, 4}};
  const Bounds b = DoubleIntegratorBoundsFromScenario(s);
  EXPECT_TRUE(std::isinf(b.state_lower[0]) && std::isinf(b.state_upper[1]));
  EXPECT_EQ(b.state_lower[2], -1.5);
  EXPECT_EQ(b.state_upper[3], 2.5);
  EXPECT_EQ(b.control_lower[1], -1);
  EXPECT_EQ(b.control_upper[1], 4);
}

TEST(ScenarioLimitsTest, CarKeepsDefaultsWhereNotGiven) {
  Scenario s;
  s.velocity_limits = std::array<double, 2>{-1, 1};
  Bounds b = CarBoundsFromScenario(s);
  EXPECT_EQ(b.state_lower[3], -1);
  EXPECT_EQ(b.state_upper[3], 1);
  EXPECT_TRUE(std::isinf(b.state_upper[2]));  // heading unbounded
  EXPECT_EQ(b.control_upper[0], 2);           // default |omega| <= 2
  s.control_limits = {{-0.5, 0.5}};
  b = CarBoundsFromScenario(s);
  EXPECT_EQ(b.control_upper[0], 0.5);
  EXPECT_EQ(b.control_upper[1], 2);
}

}  // namespace
}  // namespace kinoplan
