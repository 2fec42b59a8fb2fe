// The obstacle memory: the corridor a straight walk sweeps, against remembered points.

#include <gtest/gtest.h>

#include <cmath>

#include "pfnav/navigation/obstacle_memory.hpp"

namespace pfnav::navigation {
namespace {

constexpr double kRadius = 0.10, kMargin = 0.02, kHorizon = 5.0;

TEST(ObstacleMemory, APointOnTheAxisLimitsTheWalkToWhereTheBodyTouchesIt) {
  ObstacleMemory m(6);
  m.record(0.50, 0.0, 0);
  const auto c = m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 0);
  EXPECT_NEAR(c.travel_m, 0.50 - (kRadius + kMargin), 1e-12);
}

TEST(ObstacleMemory, AnOffAxisPointLimitsLessAndSaysItsSide) {
  ObstacleMemory m(6);
  m.record(0.50, 0.08, 0);
  const auto c = m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 0);
  const double reach = kRadius + kMargin;
  EXPECT_NEAR(c.travel_m, 0.50 - std::sqrt(reach * reach - 0.08 * 0.08), 1e-12);
  EXPECT_EQ(c.side, 1);
}

TEST(ObstacleMemory, PointsBesideTheCorridorOrBehindDoNotLimit) {
  ObstacleMemory m(6);
  m.record(0.50, -0.125, 0);  // beyond radius + margin to the right
  m.record(-0.05, 0.0, 0);    // behind the centre
  const auto c = m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 0);
  EXPECT_EQ(c.travel_m, kHorizon);
  EXPECT_EQ(c.side, 0);
}

TEST(ObstacleMemory, TheCorridorFollowsTheHeading) {
  ObstacleMemory m(6);
  m.record(1.0, 1.3, 0);  // 30 cm straight ahead of a robot at (1, 1) facing +y
  const auto c = m.clearance({1.0, 1.0, M_PI / 2}, kRadius, kMargin, kHorizon, 0);
  EXPECT_NEAR(c.travel_m, 0.30 - (kRadius + kMargin), 1e-12);
}

TEST(ObstacleMemory, PointsExpireAfterTheirAgeAndInsideTheIgnoredDisk) {
  ObstacleMemory m(6);
  m.record(0.50, 0.0, 0);
  EXPECT_LT(m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 5).travel_m, kHorizon);
  EXPECT_EQ(m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 6).travel_m, kHorizon);
  EXPECT_EQ(m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 0, {0.52, 0.0, 0.05}).travel_m,
            kHorizon);
}

TEST(ObstacleMemory, KeepsTheNewestPointsAndNothingWhenOff) {
  ObstacleMemory m(6);
  for (std::size_t k = 0; k < ObstacleMemory::kCapacity + 10; ++k) m.record(5.0, 0.0, 0);
  EXPECT_EQ(m.size(), ObstacleMemory::kCapacity);
  m.record(0.40, 0.0, 0);  // overwrites the oldest
  EXPECT_NEAR(m.clearance({0, 0, 0}, kRadius, kMargin, kHorizon, 0).travel_m, 0.28, 1e-12);
  m.clear();
  EXPECT_EQ(m.size(), 0u);
  ObstacleMemory off(0);
  off.record(0.40, 0.0, 0);
  EXPECT_EQ(off.size(), 0u);
}

}  // namespace
}  // namespace pfnav::navigation
