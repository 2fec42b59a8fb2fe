// Geometry and ray casting against hand-computed cases; world files: every shipped one loads,
// every kind of bad one is refused with the right message; ROS maps; the SVG drawing.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "pfnav/world/geometry.hpp"
#include "pfnav/world/svg.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::world {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Geometry, RayAgainstSegment) {
  const Segment wall{{2, -1}, {2, 1}};
  EXPECT_DOUBLE_EQ(*ray_segment({0, 0}, {1, 0}, wall), 2.0);
  EXPECT_FALSE(ray_segment({0, 0}, {-1, 0}, wall));           // behind
  EXPECT_FALSE(ray_segment({0, 0}, {0, 1}, wall));            // parallel
  EXPECT_DOUBLE_EQ(*ray_segment({0, 1}, {1, 0}, wall), 2.0);  // at the end point
  EXPECT_FALSE(ray_segment({0, 1.01}, {1, 0}, wall));
  const auto d = ray_segment({0, 0}, direction(kPi / 4), {{1, 0}, {1, 5}});
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, std::sqrt(2.0), 1e-12);
}

TEST(Geometry, RayAgainstCircle) {
  EXPECT_DOUBLE_EQ(*ray_circle({0, 0}, {1, 0}, {3, 0}, 1), 2.0);
  EXPECT_DOUBLE_EQ(*ray_circle({3, 0.5}, {1, 0}, {3, 0}, 1), 0.0);  // inside
  EXPECT_FALSE(ray_circle({0, 0}, {-1, 0}, {3, 0}, 1));
  EXPECT_FALSE(ray_circle({0, 2}, {1, 0}, {3, 0}, 1));
  EXPECT_NEAR(*ray_circle({0, 1}, {1, 0}, {3, 0}, 1), 3.0, 1e-9);  // tangent
}

TEST(Geometry, PolygonsAndSegments) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, square));
  EXPECT_FALSE(point_in_polygon({1.5, 0.5}, square));
  EXPECT_DOUBLE_EQ(polygon_area(square), 1.0);
  EXPECT_TRUE(segments_intersect({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}));
  EXPECT_FALSE(segments_intersect({{0, 0}, {1, 1}}, {{2, 0}, {3, 1}}));
  EXPECT_DOUBLE_EQ(point_segment_distance({0.5, 2}, {{0, 0}, {1, 0}}), 2.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({3, 0}, {{0, 0}, {1, 0}}), 2.0);
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
}

World box_world() {
  return World("t", 2.0, 1.0, {{{{1.0, 0.4}, {1.2, 0.4}, {1.2, 0.6}, {1.0, 0.6}}, "box", {}}},
               {{1.8, 0.5}, 0.05, 0.3, "red"}, {0.2, 0.5, 0});
}

TEST(World, CastsHitWallsObstaclesAndTheTarget) {
  const auto w = box_world();
  const auto obstacle = w.cast({0.2, 0.5}, 0, 5);
  EXPECT_NEAR(obstacle.distance, 0.8, 1e-12);
  EXPECT_EQ(obstacle.kind, HitKind::kObstacle);
  const auto wall = w.cast({0.2, 0.5}, kPi / 2, 5);
  EXPECT_NEAR(wall.distance, 0.5, 1e-12);
  EXPECT_EQ(wall.kind, HitKind::kWall);
  const auto target = w.cast({1.5, 0.5}, 0, 5);
  EXPECT_NEAR(target.distance, 0.25, 1e-12);
  EXPECT_EQ(target.kind, HitKind::kTarget);
  EXPECT_EQ(w.cast({1.5, 0.5}, 0, 5, false).kind, HitKind::kWall);  // without the target
  EXPECT_EQ(w.cast({1.5, 0.5}, 0, 0.1).kind, HitKind::kNone);
}

TEST(World, BlockingAndCollisions) {
  const auto w = box_world();
  EXPECT_TRUE(w.blocked({0.5, 0.5}, {1.5, 0.5}));
  EXPECT_FALSE(w.blocked({0.5, 0.8}, {1.5, 0.8}));
  EXPECT_TRUE(w.disk_collides({0.05, 0.5}, 0.1, false));  // the wall
  EXPECT_TRUE(w.disk_collides({0.95, 0.5}, 0.1, false));  // the box
  EXPECT_TRUE(w.disk_collides({1.1, 0.5}, 0.01, false));  // inside the box
  EXPECT_FALSE(w.disk_collides({0.5, 0.5}, 0.1, false));
  EXPECT_TRUE(w.disk_collides({1.7, 0.5}, 0.1, true));  // the target
  EXPECT_FALSE(w.disk_collides({1.7, 0.5}, 0.04, false));
  EXPECT_EQ(w.obstacle_at({1.1, 0.5}), 0);
  EXPECT_EQ(w.obstacle_at({0.5, 0.5}), -1);
}

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsAndDraws) {
  const auto w = read_world_file(resolve_world(GetParam()));
  EXPECT_EQ(w.name(), GetParam());
  EXPECT_DOUBLE_EQ(w.width(), 2.0);
  EXPECT_DOUBLE_EQ(w.height(), 1.9);
  const auto svg = world_svg(w);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::size_t polygons = 0;
  for (auto at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, w.obstacles().size());
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld,
                         ::testing::Values("config1", "config2", "empty", "corridor", "u-trap",
                                           "cluttered"),
                         [](const auto& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The nearest point is what a body first touches: a disk there reaches it, a smaller one does
// not (random points in every shipped world).
TEST(World, TheNearestPointIsWhereADiskFirstTouches) {
  std::mt19937 rng(7);
  for (const char* name : {"config1", "config2", "cluttered", "u-trap"}) {
    const auto w = read_world_file(resolve_world(name));
    std::uniform_real_distribution<double> x(0.05, w.width() - 0.05), y(0.05, w.height() - 0.05);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 c{x(rng), y(rng)};
      if (w.obstacle_at(c) >= 0) continue;
      const Vec2 p = w.nearest_point(c, false);
      const double d = norm(p - c);
      ASSERT_GT(d, 0) << name;
      EXPECT_TRUE(w.disk_collides(c, d + 1e-6, false)) << name << " at " << c.x << "," << c.y;
      EXPECT_FALSE(w.disk_collides(c, d - 1e-6, false)) << name << " at " << c.x << "," << c.y;
      ++checked;
    }
    EXPECT_GT(checked, 200) << name;
  }
}

// Sixteen collisions in one corner are one cross with "16" beside it; the legend shows each
// mark by its symbol, the start as a black ring (no place's path colour), the end as a square.
TEST(WorldSvg, StackedMarksAreCountedAndTheLegendShowsEachSymbol) {
  const auto w = read_world_file(resolve_world("config1"));
  std::vector<SvgMark> marks(16, SvgMark{{0.5, 0.5}, "x", "#d62728", "collision"});
  marks.push_back({{1.5, 1.0}, "x", "#d62728", "collision"});
  marks.push_back({{1.0, 1.0}, "end", "#000000", "end"});
  const std::vector<SvgPath> paths{{{{0.2, 0.2}, {1.0, 1.0}}, "#2ca02c", "P6 walking"}};
  const auto svg = world_svg(w, paths, marks);
  std::size_t crosses = 0;
  for (auto at = svg.find("<path d="); at != std::string::npos; at = svg.find("<path d=", at + 1))
    ++crosses;
  EXPECT_EQ(crosses, 3u);  // the stack, the lone one, the legend's
  EXPECT_NE(svg.find(">16</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1</text>"), std::string::npos);  // a lone mark has no count
  EXPECT_NE(svg.find(">end</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#000000\" stroke-width=\"2\"/>\n<text"), std::string::npos);
  // The start is not drawn in the green of the walk to the goal.
  const auto start = svg.find(">start</text>");
  ASSERT_NE(start, std::string::npos);
  const auto entry = svg.substr(start - 160, 160);  // the legend's start glyph and its label
  EXPECT_NE(entry.find("#000000"), std::string::npos) << entry;
  EXPECT_EQ(entry.find("#2ca02c"), std::string::npos) << entry;
}

std::string error_of(const std::string& yaml) {
  try {
    read_world(yaml, "w.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHead = "name: t\narena: { width: 2.0, height: 1.9 }\n";
const std::string kTail =
    "target: { x: 1.7, y: 1.6 }\n"
    "start: { x: 0.3, y: 0.3, heading_deg: 90 }\n";

TEST(WorldFile, AGoodFileLoads) {
  EXPECT_EQ(error_of(kHead + "obstacles:\n  - box: { x: 0.6, y: 0.5, w: 0.3, h: 0.2 }\n" + kTail),
            "");
}

TEST(WorldFile, BadWorldsAreRefusedWithTheRightMessage) {
  EXPECT_NE(error_of(kHead + "obstacles:\n  - box: { x: 1.9, y: 0.5, w: 0.3, h: 0.2 }\n" + kTail)
                .find("w.yaml:4:5: error: [world] obstacle 0 lies outside the 2.00 x 1.90 m arena"),
            std::string::npos)
      << error_of(kHead + "obstacles:\n  - box: { x: 1.9, y: 0.5, w: 0.3, h: 0.2 }\n" + kTail);
  EXPECT_NE(error_of(kHead + "obstacles:\n  - box: { x: 0.2, y: 0.2, w: 0.3, h: 0.3 }\n" + kTail)
                .find("the start is inside obstacle 0"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "target: { x: 1.7, y: 1.6 }\nstart: { x: 0.05, y: 0.3 }\n")
                .find("closer than the robot's radius"),
            std::string::npos);
  // A ring of boxes around the target.
  const std::string ring =
      "obstacles:\n"
      "  - box: { x: 1.4, y: 1.3, w: 0.6, h: 0.05 }\n"
      "  - box: { x: 1.4, y: 1.3, w: 0.05, h: 0.6 }\n";
  EXPECT_NE(error_of(kHead + ring + kTail).find("the target cannot be reached"), std::string::npos);
  EXPECT_NE(error_of("name: t\narena: { height: 1.9 }\n" + kTail).find("missing 'arena.width'"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + kTail + "colour: blue\n").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of("name: t\narena: { width: two, height: 1.9 }\n" + kTail)
                .find("w.yaml:2:17: error: [world] 'arena.width' must be a number, not 'two'"),
            std::string::npos)
      << error_of("name: t\narena: { width: two, height: 1.9 }\n" + kTail);
  EXPECT_NE(error_of(kHead +
                     "obstacles:\n  - polygon: [[0.5, 0.5], [1.0, 1.0], [1.0, 0.5], "
                     "[0.5, 1.0]]\n" +
                     kTail)
                .find("crosses itself"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "target: { x: 1.7, y: 1.6 \n").find("w.yaml:"), std::string::npos);
  EXPECT_NE(error_of(kHead + "target: { x: 2.5, y: 1.6 }\nstart: { x: 0.3, y: 0.3 }\n")
                .find("the target lies outside the arena"),
            std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("a world file is a mapping"), std::string::npos);
  // A key twice (the parser keeps both; the reader would see one), at any depth.
  EXPECT_NE(error_of(kHead + kTail + "start: { x: 0.5, y: 0.3 }\n")
                .find("w.yaml:5:1: error: [world] key 'start' appears twice (first on line 4)"),
            std::string::npos)
      << error_of(kHead + kTail + "start: { x: 0.5, y: 0.3 }\n");
  EXPECT_NE(error_of(kHead + "target: { x: 1.7, y: 1.6, x: 1.2 }\nstart: { x: 0.3, y: 0.3 }\n")
                .find("key 'x' appears twice"),
            std::string::npos);
}

TEST(WorldFile, ARosMapBecomesObstacles) {
  const auto dir =
      std::filesystem::path(::testing::TempDir()) / ("pfnav_map_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // 10 x 10 cells of 0.1 m; a 2 x 3 block of occupied (black) cells, binary PGM.
  {
    std::ofstream pgm(dir / "lab.pgm", std::ios::binary);
    pgm << "P5\n# a test map\n10 10\n255\n";
    for (int r = 0; r < 10; ++r) {
      for (int c = 0; c < 10; ++c)
        pgm.put(static_cast<char>(r >= 2 && r < 5 && c >= 6 && c < 8 ? 0 : 254));
    }
    std::ofstream(dir / "lab.yaml") << "image: lab.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n";
    std::ofstream(dir / "w.yaml") << "name: lab\nmap: lab.yaml\ntarget: { x: 0.8, y: 0.2 }\n"
                                     "start: { x: 0.2, y: 0.2 }\n";
  }
  const auto w = read_world_file((dir / "w.yaml").string());
  EXPECT_DOUBLE_EQ(w.width(), 1.0);
  EXPECT_DOUBLE_EQ(w.height(), 1.0);
  ASSERT_EQ(w.obstacles().size(), 1u);  // the three rows merge into one box
  // Image rows 2..4 from the top are y 0.5..0.8 from the bottom; columns 6..7 are x 0.6..0.8.
  const auto hit = w.cast({0.2, 0.65}, 0, 5);
  EXPECT_NEAR(hit.distance, 0.4, 1e-9);
  EXPECT_EQ(hit.kind, HitKind::kObstacle);
  std::ofstream(dir / "bad.yaml") << "image: lab.pgm\nresolution: 0.1\n";
  std::ofstream(dir / "w2.yaml") << "name: lab\nmap: bad.yaml\ntarget: { x: 0.8, y: 0.2 }\n"
                                    "start: { x: 0.2, y: 0.2 }\n";
  try {
    read_world_file((dir / "w2.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing 'origin'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pfnav::world
