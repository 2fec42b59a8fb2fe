// The mapping module against hand-made cases: the inverse sensor model (a reading frees the
// beam and marks its end; a far reading only frees; a fold-back gap is left unknown), the
// costmap's obstacle distances, Dijkstra round a wall, waypoints that cut no corner, exploration
// goals at the edge of the known and scored by what they show, blacklisting, and the localizer
// (exact without noise, pulled back to the map's truth with it).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pfnav/mapping/localizer.hpp"
#include "pfnav/mapping/mapper.hpp"
#include "pfnav/mapping/occupancy_grid.hpp"
#include "pfnav/mapping/particle_maps.hpp"
#include "pfnav/mapping/planner.hpp"
#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {
namespace {

constexpr double kPi = std::numbers::pi;

// The grid's cells between two corners, in metres.
OccupancyGrid::Extent box_of(const OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  const int a = g.index(x0, y0), b = g.index(x1, y1);
  return OccupancyGrid::Extent{g.column(a), g.row(a), g.column(b), g.row(b)};
}

TEST(OccupancyGrid, AReadingFreesItsBeamAndMarksItsEnd) {
  OccupancyGrid g({0.05, 4});
  RangerModel m;
  for (int k = 0; k < 3; ++k) g.add_reading(0, 0, 0, 0.80, m);
  EXPECT_TRUE(g.free(g.index(0.40, 0.0)));
  EXPECT_TRUE(g.free(g.index(0.70, 0.0)));
  EXPECT_TRUE(g.occupied(g.index(0.81, 0.0)));
  EXPECT_FALSE(g.known(g.index(1.00, 0.0)));   // behind the hit
  EXPECT_FALSE(g.known(g.index(0.40, 0.30)));  // beside the beam
}

TEST(OccupancyGrid, AFarReadingOnlyClears) {
  OccupancyGrid g({0.05, 6});
  RangerModel m;
  m.blind_m = 0.30;  // the body covers the fold-back: a far reading frees from the sensor on
  for (int k = 0; k < 3; ++k) g.add_reading(0, 0, kPi / 2, 2.5, m);
  EXPECT_TRUE(g.free(g.index(0.0, 0.05)));
  EXPECT_TRUE(g.free(g.index(0.0, 0.95)));
  for (double y = 0.0; y < 3.0; y += 0.05) EXPECT_FALSE(g.occupied(g.index(0.0, y))) << y;
  EXPECT_FALSE(g.known(g.index(0.0, 1.2)));  // beyond what a far reading vouches for
  // Without the body over it, a far reading may be an object folded back below 20 cm.
  OccupancyGrid h({0.05, 6});
  m.blind_m = 0.10;
  for (int k = 0; k < 3; ++k) h.add_reading(0, 0, kPi / 2, 2.5, m);
  EXPECT_FALSE(h.known(h.index(0.0, 0.12)));
  EXPECT_TRUE(h.free(h.index(0.0, 0.5)));
}

TEST(OccupancyGrid, OutsideTheExtentIsIgnored) {
  OccupancyGrid g({0.05, 2});
  EXPECT_EQ(g.index(1.5, 0.0), -1);
  EXPECT_EQ(g.index(std::nan(""), 0.0), -1);
  g.add_reading(0.9, 0, 0, 1.0, RangerModel{});  // runs off the grid: no crash
  g.add_contact(5, 5);
  g.add_reading(0, 0, 0, std::nan(""), RangerModel{});
  SUCCEED();
}

// A 3 m square room with a wall across x = 0 from y = -1.5 up to y = 0.6 (a gap above).
OccupancyGrid walled_room() {
  OccupancyGrid g({0.05, 3.2});
  g.set_all([](double x, double y) {
    return std::fabs(x) > 1.45 || std::fabs(y) > 1.45 || (std::fabs(x) < 0.05 && y < 0.6);
  });
  return g;
}

TEST(Planner, ClearanceIsTheDistanceToTheNearestObstacle) {
  const auto g = walled_room();
  Planner p(g, {});
  p.update_costmap();
  EXPECT_EQ(p.clearance(g.index(0.0, -1.0)), 0);
  EXPECT_NEAR(p.clearance(g.index(0.52, -1.0)), 0.50, 0.06);
  EXPECT_NEAR(p.clearance(g.index(-1.0, -1.0)), 0.47, 0.06);  // wall at x = -1.45
}

TEST(Planner, GoesRoundTheWallThroughTheGap) {
  const auto g = walled_room();
  Planner p(g, {});
  p.update_costmap();
  p.plan_from(-0.8, -1.0);
  const int goal = g.index(0.8, -1.0);
  ASSERT_TRUE(p.reachable(goal));
  // Up to the gap (y ≥ 0.6 + lethal) and down again: far longer than the 1.6 m straight line.
  EXPECT_GT(p.cost_to(goal), 2 * (0.6 + 1.0) + 1.0);
  double highest = -10;
  for (int c = goal; c >= 0; c = p.parent(c)) highest = std::max(highest, g.y_of(g.row(c)));
  EXPECT_GT(highest, 0.6 + p.spec().lethal_m - 0.05);
  EXPECT_FALSE(p.straight_clear(-0.8, -1.0, 0.8, -1.0, true));
  // The first waypoint is a straight walk that does not cross the wall.
  const int w = p.waypoint(goal, -0.8, -1.0, 0.30);
  ASSERT_GE(w, 0);
  EXPECT_LT(g.x_of(g.column(w)), -0.05);
  EXPECT_TRUE(p.straight_clear(-0.8, -1.0, g.x_of(g.column(w)), g.y_of(g.row(w)), true));
}

TEST(Planner, AClosedWallLeavesTheOtherSideUnreachable) {
  OccupancyGrid g({0.05, 3.2});
  g.set_all([](double x, double y) {
    return std::fabs(x) > 1.45 || std::fabs(y) > 1.45 || std::fabs(x) < 0.05;
  });
  Planner p(g, {});
  p.update_costmap();
  p.plan_from(-0.8, 0.0);
  EXPECT_FALSE(p.reachable(g.index(0.8, 0.0)));
  EXPECT_TRUE(p.reachable(g.index(-0.8, 1.0)));
}

TEST(Planner, ExplorationGoesToTheEdgeOfTheKnownAndSkipsTheBlacklisted) {
  // Known free: x < 0; unknown beyond; everything looked at where it is known.
  OccupancyGrid g({0.05, 3});
  g.set_all([](double, double) { return false; });
  OccupancyGrid partial({0.05, 3});
  for (int k = 0; k < 4; ++k)
    for (double y = -1.2; y <= 1.2; y += 0.05) {
      partial.add_reading(-1.4, y, 0, 1.6, RangerModel{});  // frees x up to 0.15
      partial.add_view(-1.4, y, 0, 0.01, 1.3);
    }
  Planner p(partial, {});
  p.update_costmap();
  p.plan_from(-1.0, 0.0);
  const Goal goal = p.best_goal();
  ASSERT_GE(goal.cell, 0);
  // A free cell at the edge of the known (next to unknown space), not where the robot stands.
  EXPECT_TRUE(partial.free(goal.cell));
  const int i = partial.column(goal.cell), j = partial.row(goal.cell);
  bool edge = false;
  for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
    edge = edge || !partial.known(partial.at(i + di, j + dj));
  EXPECT_TRUE(edge);
  EXPECT_NE(goal.cell, partial.index(-1.0, 0.0));
  EXPECT_GT(goal.size, 10);
  p.blacklist(goal.cell, 3.0);  // all of it
  EXPECT_EQ(p.best_goal().cell, -1);
  // A known, looked-at world has no goal at all.
  Planner known(g, {});
  known.update_costmap();
  known.plan_from(0.0, 0.0);
  EXPECT_GE(known.best_goal().cell, 0);  // known but never looked at by the camera
}

// A goal is worth what the robot would see from it: a door into unknown space beats a sliver
// of unknown floor beside the robot (what the gaps between the rays of a turning sweep leave),
// though the sliver is much nearer and scored by its cluster's size alone would win.
TEST(Planner, AGoalIsScoredByWhatItShowsNotByHowNearItIs) {
  // A 3 m room, a wall at x = 0.2 with a 0.4 m door in it; beyond the wall unknown.
  OccupancyGrid g({0.05, 3.2});
  g.set_all([](double x, double y) {
    const bool wall = std::fabs(x - 0.2) < 0.03 && std::fabs(y) > 0.2;
    return std::fabs(x) > 1.45 || std::fabs(y) > 1.45 || wall;
  });
  g.assign(box_of(g, 0.24, -1.4, 1.4, 1.4), [](int) { return 0.0; });    // beyond the wall
  g.assign(box_of(g, -0.8, 0.3, -0.76, 0.34), [](int) { return 0.0; });  // a sliver, 2 × 2 cells
  for (double y = -1.4; y <= 1.4; y += 0.025) {
    g.add_view(0.1, y, kPi, 0.001, 1.6);  // the camera has searched the near room twice
    g.add_view(0.1, y, kPi, 0.001, 1.6);
  }
  Planner p(g, {});
  p.update_costmap();
  p.plan_from(-0.9, 0.3);
  const int beside_sliver = g.index(-0.85, 0.3), at_door = g.index(0.15, 0.0);
  ASSERT_TRUE(p.is_goal(beside_sliver));
  ASSERT_TRUE(p.is_goal(at_door));
  EXPECT_LT(p.view_gain(beside_sliver), 0.05);
  EXPECT_GT(p.view_gain(at_door), 0.3);
  const Goal goal = p.best_goal();
  ASSERT_GE(goal.cell, 0);
  EXPECT_GT(g.x_of(g.column(goal.cell)), 0.0);  // at the door, not beside the sliver
  EXPECT_LT(std::fabs(g.y_of(g.row(goal.cell))), 0.2);
}

TEST(Planner, OnceTheTargetIsSeenTheGoalIsOnTheWayToIt) {
  // A known middle room between two walls with a 0.4 m door each (x = -0.9 and x = 0.9);
  // beyond both, unknown. The robot stands near the west door; the target was seen east.
  OccupancyGrid g({0.05, 3.2});
  g.set_all([](double x, double y) {
    const bool wall = std::fabs(std::fabs(x) - 0.9) < 0.03 && std::fabs(y) > 0.2;
    return std::fabs(x) > 1.45 || std::fabs(y) > 1.45 || wall;
  });
  g.assign(box_of(g, 0.94, -1.4, 1.4, 1.4), [](int) { return 0.0; });
  g.assign(box_of(g, -1.4, -1.4, -0.94, 1.4), [](int) { return 0.0; });
  for (double y = -1.4; y <= 1.4; y += 0.025) {  // the camera has searched the middle room
    for (const double dir : {0.0, kPi}) {
      g.add_view(0.0, y, dir, 0.001, 0.85);
      g.add_view(0.0, y, dir, 0.001, 0.85);
    }
  }
  Planner p(g, {});
  p.update_costmap();
  p.plan_from(-0.6, 0.0);
  const Goal nearest_view = p.best_goal();
  ASSERT_GE(nearest_view.cell, 0);
  EXPECT_LT(g.x_of(g.column(nearest_view.cell)), 0.0);  // the west door: as much to see, nearer
  const Goal toward = p.goal_toward(1.3, 0.0);
  ASSERT_GE(toward.cell, 0);
  EXPECT_GT(g.x_of(g.column(toward.cell)), 0.5);  // the east door, on the way to the target
  EXPECT_LT(std::fabs(g.y_of(g.row(toward.cell))), 0.2);
  EXPECT_TRUE(p.is_goal(toward.cell));
  EXPECT_DOUBLE_EQ(toward.cost, p.cost_to(toward.cell));
  p.blacklist(toward.cell, 0.3);  // that door proves impassable: the next goal lies elsewhere
  const Goal next = p.goal_toward(1.3, 0.0);
  ASSERT_GE(next.cell, 0);
  EXPECT_GT(std::hypot(g.x_of(g.column(next.cell)) - g.x_of(g.column(toward.cell)),
                       g.y_of(g.row(next.cell)) - g.y_of(g.row(toward.cell))),
            0.3);
}

TEST(Localizer, WithoutNoiseItFollowsTheOdometryExactly) {
  Localizer l(20, {0, 0, 0, 0, 0}, 3);
  l.walk(0.30, 8);
  l.turn(kPi / 2);
  l.walk(0.15, 4);
  const auto e = l.estimate();
  EXPECT_NEAR(e.x, 0.30, 1e-9);
  EXPECT_NEAR(e.y, 0.15, 1e-9);
  EXPECT_NEAR(e.heading, kPi / 2, 1e-9);
  EXPECT_NEAR(e.spread_m, 0, 1e-9);
}

TEST(Localizer, AWalkWithNoMeasuredLengthTakesTheStepNoise) {
  const MotionNoiseModel noise{0.15, 0, 0, 0, 0};
  Localizer measured(200, noise, 5), nominal(200, noise, 5);
  measured.walk(0.5, 12);
  nominal.walk(0.5, 12, false);
  EXPECT_NEAR(measured.estimate().x, 0.5, 1e-9);
  EXPECT_NEAR(measured.estimate().spread_m, 0, 1e-9);
  EXPECT_NEAR(nominal.estimate().x, 0.5, 0.05);
  EXPECT_NEAR(nominal.estimate().spread_m, 0.5 * 0.15, 0.02);  // σ of the length
}

TEST(Localizer, ReadingsOfAKnownWallPullTheEstimateBack) {
  // A wall at 45° across the robot's front right (the line y = x - 0.6); the robot at the origin,
  // facing +x. Its front and right beams meet the wall obliquely, so their ranges change fast
  // with the heading; the left beam sees nothing within range. Noisy turns spread the heading;
  // the readings bring it back.
  OccupancyGrid g({0.04, 3});
  g.set_all(
      [](double x, double y) { return y < x - 0.6 || std::fabs(x) > 1.45 || std::fabs(y) > 1.45; });
  Localizer l(300, {0.15, 0.01, 3.0, 0.0, 0.3}, 11);
  RangerModel m;
  const std::array<Beam, 3> beams{Beam{0, -0.06, 0.66}, Beam{kPi / 2, -0.06, 2.5},
                                  Beam{-kPi / 2, -0.06, 0.66}};
  double spread_before = 0;
  for (int k = 0; k < 6; ++k) {
    l.turn(kPi / 4);
    l.turn(-kPi / 4);
    if (k == 0) spread_before = l.estimate().spread_rad;
    l.weigh(g, beams, m);
  }
  const auto e = l.estimate();
  EXPECT_NEAR(e.heading, 0, 4 * kPi / 180);
  EXPECT_LT(e.spread_rad, spread_before / 2);
}

TEST(Mapper, TheStartIsFreeAndReadingsBuildTheMap) {
  MapSpec spec;
  spec.grid = {0.04, 4};
  Mapper m(spec, {0, 0, 0, 0, 0}, 1);
  m.start(0.10);
  EXPECT_TRUE(m.grid().free(m.grid().index(0.05, 0.05)));
  for (int k = 0; k < 3; ++k) {
    m.walked(0.0, 1);
    m.sensed({Beam{0, -0.06, 0.66}, Beam{kPi / 2, -0.06, -1}, Beam{-kPi / 2, -0.06, 0.40}});
  }
  EXPECT_TRUE(m.grid().occupied(m.grid().index(0.61, 0.0)));
  EXPECT_TRUE(m.grid().occupied(m.grid().index(0.0, -0.35)));
  EXPECT_GT(m.updates(), 0);
  EXPECT_LT(m.planner().clearance(m.grid().index(0.45, 0.0)), 0.2);
}

TEST(Ray, ADirectionTurnedIsTheDirectionOfTheSumOfTheAngles) {
  for (const double a : {0.0, 0.3, -1.2, 2.9, 4.0})
    for (const double b : {0.0, kPi / 2, -kPi / 2, 0.7}) {
      const auto d = ray::Direction::of(a).turned(ray::Direction::of(b));
      EXPECT_NEAR(d.c, std::cos(a + b), 1e-12);
      EXPECT_NEAR(d.s, std::sin(a + b), 1e-12);
    }
}

TEST(OccupancyGrid, AViewIsWorthTakingUntilItsFloorHasBeenLookedAtTwice) {
  OccupancyGrid g({0.04, 4});
  const double half_fov = 0.3, range = 1.0;
  const double fresh = g.unlooked_in_view(0, 0, 0, half_fov, range);
  // Each ray crosses range·(|cos| + |sin|) / cell cells; over ±0.3 rad that is about 1.15×.
  double crossed = 0;
  for (int k = 0; k <= 100; ++k) {
    const double a = -half_fov + 2 * half_fov * k / 100;
    crossed += range * (std::fabs(std::cos(a)) + std::fabs(std::sin(a))) / 0.04 / 101;
  }
  EXPECT_NEAR(fresh, crossed, 2);
  g.add_view(0, 0, 0, half_fov, range);
  EXPECT_NEAR(g.unlooked_in_view(0, 0, 0, half_fov, range), fresh, 1e-9);  // one frame: not yet
  g.add_view(0, 0, 0, half_fov, range);
  EXPECT_LT(g.unlooked_in_view(0, 0, 0, half_fov, range), 0.5);
  EXPECT_NEAR(g.unlooked_in_view(0, 0, 3.14, half_fov, range), fresh, 1);  // behind: all new
  // A wall half a metre ahead: the view ends there, so there is less to see.
  OccupancyGrid walled({0.04, 4});
  for (int k = 0; k < 3; ++k)
    for (double y = -0.4; y <= 0.4; y += 0.02) walled.add_contact(0.5, y);
  EXPECT_LT(walled.unlooked_in_view(0, 0, 0, half_fov, range), 0.6 * fresh);
}

TEST(ParticleMaps, EachParticleMapsAloneAndResamplingCopiesTheParent) {
  OccupancyGrid g({0.04, 4});
  ParticleMaps maps(g, 3);
  RangerModel m;
  for (int k = 0; k < 3; ++k) maps.add_reading(0, 0, 0, 0, 0.80, m);
  maps.add_contact(2, 0, 0.5);
  const int wall = g.index(0.81, 0.0), beam = g.index(0.40, 0.0), contact = g.index(0, 0.5);
  EXPECT_GT(maps.klass(0, wall), 0);
  EXPECT_LT(maps.klass(0, beam), 0);
  EXPECT_EQ(maps.klass(1, wall), 0);
  EXPECT_GT(maps.klass(2, contact), 0);
  const std::array<int, 3> parents{2, 0, 0};
  maps.follow(parents);
  EXPECT_GT(maps.klass(0, contact), 0);
  EXPECT_EQ(maps.klass(0, wall), 0);
  EXPECT_GT(maps.klass(1, wall), 0);
  EXPECT_GT(maps.klass(2, wall), 0);
  maps.copy_to(1, g);
  EXPECT_TRUE(g.occupied(wall));
  EXPECT_TRUE(g.free(beam));
  EXPECT_FALSE(g.known(contact));
  maps.clear();
  for (int p = 0; p < 3; ++p) EXPECT_EQ(maps.klass(p, wall), 0);
}

TEST(Mapper, WithoutNoiseOneMapAndTheParticlesMapsAgree) {
  // Every particle at the same pose: their maps, and the one the planner gets, are the shared
  // map's, cell by cell. (Lengths off the cells' edges: the estimate, a weighted mean, may
  // differ from a particle's pose in the last bit.)
  MapSpec shared, own;
  shared.grid = own.grid = {0.04, 4};
  shared.particle_maps = false;
  shared.particles = own.particles = 20;
  Mapper a(shared, {0, 0, 0, 0, 0}, 1), b(own, {0, 0, 0, 0, 0}, 1);
  for (auto* m : {&a, &b}) {
    m->start(0.10);
    for (int k = 0; k < 6; ++k) {
      m->walked(0.037, 1);
      if (k == 3) m->turned(kPi / 7);
      m->sensed({Beam{0, -0.06, 0.653}, Beam{kPi / 2, -0.06, -1}, Beam{-kPi / 2, -0.06, 0.411}});
    }
    m->bumped();
  }
  int known = 0;
  for (int k = 0; k < static_cast<int>(a.grid().cells()); ++k) {
    ASSERT_EQ(a.grid().occupied(k), b.grid().occupied(k)) << k;
    ASSERT_EQ(a.grid().free(k), b.grid().free(k)) << k;
    known += a.grid().known(k);
  }
  EXPECT_GT(known, 50);
  EXPECT_NEAR(a.pose().x, b.pose().x, 1e-12);
}

}  // namespace
}  // namespace pfnav::mapping
