// An object's edge between two neighbouring readings of one beam: where its corner must be.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pfnav/navigation/beam_edges.hpp"

namespace pfnav::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(BeamEdges, ATurnPieceFromAHitToAFarReadingPutsTheEdgeBetweenAtTheHitsRange) {
  // The front beam hits something 30 cm away, then, 10° further left, sees nothing near.
  const BeamReading hit{0, 0, 0, 0.30}, open{0, 0, 10 * kDeg, 1.20};
  const EdgeRule all{.fill = 1.0};
  const auto e = edge_points(hit, open, all);
  ASSERT_GE(e.count, 1);
  for (int k = 0; k < e.count; ++k) {
    const auto& p = e.points[static_cast<std::size_t>(k)];
    EXPECT_NEAR(std::hypot(p.x, p.y), 0.30, 1e-9);  // at the hit's range
    const double angle = std::atan2(p.y, p.x);
    EXPECT_GT(angle, 0);  // beside the hit's ray, short of the open one
    EXPECT_LT(angle, 10 * kDeg);
  }
  // About 2 cm apart: 10° at 30 cm is 5.2 cm, split in 3.
  EXPECT_EQ(e.count, 2);
  // The order of the two readings does not matter.
  EXPECT_EQ(edge_points(open, hit, all).count, e.count);
  // By default only the half of the gap beside the hit.
  const auto half = edge_points(hit, open);
  ASSERT_EQ(half.count, 1);
  EXPECT_LT(std::atan2(half.points[0].y, half.points[0].x), 5 * kDeg + 1e-9);
}

TEST(BeamEdges, AStepAlongAFaceThatEndsPutsTheEdgeBetweenTheTwoSensorPositions) {
  // The left beam (pointing +y) sees a face 25 cm away, then, one 5 cm step on, nothing.
  const BeamReading face{0, 0, 90 * kDeg, 0.25}, past{0.05, 0, 90 * kDeg, 1.10};
  const auto e = edge_points(face, past);
  ASSERT_GE(e.count, 1);
  for (int k = 0; k < e.count; ++k) {
    const auto& p = e.points[static_cast<std::size_t>(k)];
    EXPECT_NEAR(p.y, 0.25, 1e-9);
    EXPECT_GT(p.x, 0);
    EXPECT_LT(p.x, 0.05);
  }
}

TEST(BeamEdges, NoEdgeOnOneFaceBetweenFarReadingsOrBetweenReadingsThatAreNotNeighbours) {
  const BeamReading a{0, 0, 0, 0.30};
  EXPECT_EQ(edge_points(a, {0, 0, 10 * kDeg, 0.35}).count, 0);  // the same face, a little further
  EXPECT_EQ(edge_points({0, 0, 0, 0.95}, {0, 0, 10 * kDeg, 1.30}).count, 0);  // no hit: too noisy
  EXPECT_EQ(edge_points(a, {0, 0, 30 * kDeg, 1.20}).count, 0);                // a whole turn apart
  EXPECT_EQ(edge_points(a, {0.20, 0, 0, 1.20}).count, 0);                     // a long walk apart
  EXPECT_FALSE(neighbours(a, {0, 0, 30 * kDeg, 1.20}));
  EXPECT_TRUE(neighbours(a, {0.05, 0, -10 * kDeg, 1.20}));
}

TEST(BeamEdges, AWideGapIsFilledWithPointsAtMostTwoCentimetresApart) {
  // The widest neighbours: 15° at 85 cm (22 cm of arc) and a step's shift.
  const auto e = edge_points({0, 0, 0, 0.85}, {0.06, 0, 15 * kDeg, 2.0}, {.fill = 1.0});
  ASSERT_GE(e.count, 10);
  EXPECT_LE(e.count, EdgePoints::kCapacity);
  for (int k = 1; k < e.count; ++k) {
    const auto& p = e.points[static_cast<std::size_t>(k - 1)];
    const auto& q = e.points[static_cast<std::size_t>(k)];
    EXPECT_LE(std::hypot(q.x - p.x, q.y - p.y), EdgeRule{}.spacing_m + 1e-9);
  }
}

}  // namespace
}  // namespace pfnav::navigation
