#include "planning/scenario_limits.h"

#include <cmath>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

TEST(ScenarioLimitsTest, NoLimitsKeepTheDefaults) {
  Scenario s;
  const Bounds b = BoundsFromScenarioLimits(s, Bounds::Unbounded(4, 2), {2, 3});
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isinf(b.state_upper[i]));
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(std::isinf(b.control_lower[i]));
}

TEST(ScenarioLimitsTest, VelocityBoundsEveryVelocityIndexAndControlsInOrder) {
  Scenario s;
  s.velocity_limits = std::array<double, 2>{-1.5, 2.5};
  s.control_limits = {{-3, 3}, {-1, 4}};
  const Bounds b = BoundsFromScenarioLimits(s, Bounds::Unbounded(4, 2), {2, 3});
  EXPECT_TRUE(std::isinf(b.state_lower[0]) && std::isinf(b.state_upper[1]));
  EXPECT_EQ(b.state_lower[2], -1.5);
  EXPECT_EQ(b.state_upper[2], 2.5);
  EXPECT_EQ(b.state_lower[3], -1.5);
  EXPECT_EQ(b.state_upper[3], 2.5);
  EXPECT_EQ(b.control_lower[0], -3);
  EXPECT_EQ(b.control_lower[1], -1);
  EXPECT_EQ(b.control_upper[1], 4);
}

TEST(ScenarioLimitsTest, WhatIsNotGivenKeepsFiniteDefaults) {
  // A car-like system: speed at index 3, finite defaults everywhere bounded.
  Bounds defaults = Bounds::Unbounded(4, 2);
  defaults.state_lower[3] = -2;
  defaults.state_upper[3] = 2;
  defaults.control_lower.setConstant(-2);
  defaults.control_upper.setConstant(2);
  Scenario s;
  s.velocity_limits = std::array<double, 2>{-1, 1};
  Bounds b = BoundsFromScenarioLimits(s, defaults, {3});
  EXPECT_EQ(b.state_lower[3], -1);
  EXPECT_EQ(b.state_upper[3], 1);
  EXPECT_TRUE(std::isinf(b.state_upper[2]));
  EXPECT_EQ(b.control_upper[0], 2);
  s.control_limits = {{-0.5, 0.5}};  // one entry: only control 0 changes
  b = BoundsFromScenarioLimits(s, defaults, {3});
  EXPECT_EQ(b.control_upper[0], 0.5);
  EXPECT_EQ(b.control_upper[1], 2);
  s.control_limits = {{-0.5, 0.5}, {-1, 1}, {-7, 7}};  // beyond the control dimension: ignored
  b = BoundsFromScenarioLimits(s, defaults, {3});
  EXPECT_EQ(b.control_lower.size(), 2);
  EXPECT_EQ(b.control_upper[1], 1);
}

}  // namespace
}  // namespace kinoplan
