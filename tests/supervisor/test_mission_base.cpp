// `base:` in a mission file: a variant names the mission it extends and says only what differs.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "pfnav/world/world.hpp"
#include "support/temp_dir.hpp"

namespace pfnav::supervisor {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& path) {
  try {
    read_mission_file(path);
  } catch (const InputError& e) {
    return e.diagnostics().front().to_string();
  }
  return "";
}

const ActivityBinding& place(const MissionFile& m, const std::string& id) {
  for (const auto& b : m.activities)
    if (b.place == id) return b;
  throw std::logic_error("no place " + id);
}

TEST(MissionBase, AVariantSaysOnlyWhatDiffers) {
  const pfnav::testing::TempDir dir;
  const auto robust = read_mission_file(resolve_mission("robust"));
  const auto path = dir.file("slow.yaml",
                             "base: robust\n"
                             "time_limit_s: 300\n"
                             "places:\n"
                             "  P6: { activity: walk_to_goal, reach_cm: 25 }\n"
                             "transitions:\n"
                             "  T2: { guard: target_visible && target_pixels > 9, priority: 2 }\n"
                             "verify:\n"
                             "  own: AG !(P6 && P11)\n");
  const auto slow = read_mission_file(path);
  EXPECT_EQ(slow.name, "slow");
  EXPECT_EQ(slow.time_limit_s, 300);
  EXPECT_EQ(slow.net_path, robust.net_path);
  EXPECT_EQ(slow.obstacle_memory_motions, robust.obstacle_memory_motions);
  ASSERT_EQ(slow.bases.size(), 1u);
  EXPECT_EQ(fs::path(slow.bases[0]).filename(), "mission-robust.yaml");
  // Same places and transitions in the same order, the overridden ones replaced whole.
  ASSERT_EQ(slow.activities.size(), robust.activities.size());
  ASSERT_EQ(slow.transitions.size(), robust.transitions.size());
  for (std::size_t i = 0; i < slow.activities.size(); ++i)
    EXPECT_EQ(slow.activities[i].place, robust.activities[i].place);
  EXPECT_EQ(place(slow, "P6").parameters.at("reach_cm"), std::vector<double>{25});
  EXPECT_EQ(place(slow, "P6").parameters.count("explore_moves"), 0u);
  EXPECT_EQ(place(slow, "P6").file, path);
  EXPECT_EQ(place(slow, "P2").file, slow.bases[0]);
  EXPECT_EQ(slow.properties.size(), robust.properties.size() + 1);
  for (const auto& t : slow.transitions) {
    if (t.transition == "T2") {
      EXPECT_EQ(t.priority, 2);
    }
  }
}

TEST(MissionBase, AShippedBaseIsFoundByNameOrFileNameFromAnyFolder) {
  const pfnav::testing::TempDir dir;
  for (const std::string base : {"robust", "mission-robust.yaml"}) {
    const auto m = read_mission_file(dir.file("v.yaml", "base: " + base + "\n"));
    ASSERT_EQ(m.bases.size(), 1u) << base;
    EXPECT_EQ(fs::path(m.bases[0]).filename(), "mission-robust.yaml") << base;
  }
  // The shipped map mission is one such variant.
  const auto map = read_mission_file(resolve_mission("map"));
  ASSERT_EQ(map.bases.size(), 1u);
  EXPECT_TRUE(map.navigate_by_map);
  EXPECT_EQ(map.obstacle_memory_motions, 12);  // its own, not the base's 6
  EXPECT_EQ(map.obstacle_memory_margin_cm, 2);
}

TEST(MissionBase, AVariantWithNothingOfItsOwnRunsAsItsBase) {
  const pfnav::testing::TempDir dir;
  const auto path = dir.file("same.yaml", "base: map\n");
  RunOptions a, b;
  a.mission = "map";
  b.mission = path;
  a.seed = b.seed = 5;
  a.world = b.world = "config2";
  const auto ra = run_mission(a), rb = run_mission(b);
  EXPECT_EQ(ra.fired, rb.fired);
  EXPECT_EQ(ra.outcome, rb.outcome);
  EXPECT_EQ(ra.motions, rb.motions);
}

TEST(MissionBase, ProblemsAreReportedInTheFileThatHasThem) {
  const pfnav::testing::TempDir dir;
  dir.file("base.yaml",
           "net: " + resolve_mission("paper").substr(0, resolve_mission("paper").rfind('/')) +
               "/supervisor-paper.pnml\n"
               "places: { P1: wait, P2: fly, P3: turn_to_goal, P4: focus, P5: compute_distance,"
               " P6: walk_to_goal, P7: knock_down, P8: done, P9: explore, P10: change_direction }\n"
               "transitions: { T1: instructed, T2: target_visible, T3: turn_done, T4: centered,"
               " T5: '0', T6: '0', T7: '0', T8: '0', T9: '0', T10: '0', T11: '0', T12: '0',"
               " T13: '0', T14: '0' }\n");
  const auto fixed = dir.file("fixed.yaml", "base: base.yaml\nplaces:\n  P2: search\n");
  EXPECT_EQ(place(read_mission_file(fixed), "P2").activity, "search");
  RunOptions o;
  o.mission = fixed;
  EXPECT_NO_THROW(run_mission(o));
  // The base's unknown activity, inherited: the error points at the base's line.
  const auto inherits = dir.file("inherits.yaml", "base: base.yaml\ntime_limit_s: 10\n");
  o.mission = inherits;
  try {
    run_mission(o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    const auto text = e.diagnostics().front().to_string();
    EXPECT_NE(text.find("base.yaml:2:"), std::string::npos) << text;
    EXPECT_NE(text.find("unknown activity 'fly'"), std::string::npos) << text;
  }
  // A base that does not exist, a key the base reader refuses.
  const auto missing = dir.file("missing.yaml", "name: m\nbase: nowhere.yaml\n");
  EXPECT_NE(error_of(missing).find("missing.yaml:2:7: error: [mission] 'base: nowhere.yaml': no "
                                   "such mission file"),
            std::string::npos)
      << error_of(missing);
  dir.file("bad.yaml", "base: robust\nbogus: 1\n");
  const auto bad_base = dir.file("uses-bad.yaml", "base: bad.yaml\n");
  EXPECT_NE(error_of(bad_base).find("bad.yaml:2:1: error: [mission] unknown key 'bogus'"),
            std::string::npos)
      << error_of(bad_base);
  EXPECT_NE(error_of(bad_base).find("hint: read as the base of " + bad_base + ":1:7"),
            std::string::npos)
      << error_of(bad_base);
}

TEST(MissionBase, PlaceColoursComeFromTheMissionFileOrTheActivity) {
  const pfnav::testing::TempDir dir;
  const auto path = dir.file("pink.yaml",
                             "base: paper\n"
                             "places:\n"
                             "  P6: { activity: walk_to_goal, reach_cm: 19, guarded: 0, "
                             "explore_moves: 0, color: \"#ff00aa\" }\n");
  RunOptions o;
  o.mission = path;
  o.world = "config1";
  o.seed = 2;
  const auto r = run_mission(o);
  EXPECT_EQ(r.place_styles.at("P6").color, "#ff00aa");
  EXPECT_EQ(r.place_styles.at("P2").color, "#1f77b4");  // search's, from the base's binding
  EXPECT_EQ(r.place_styles.at("P1").color, "");         // wait: none (grey)
  EXPECT_EQ(r.place_styles.at("P2").label, "P2 Robot searching goal");
  const auto svg = run_svg(r, world::read_world_file(world::resolve_world("config1")));
  EXPECT_NE(svg.find("#ff00aa"), std::string::npos);
  EXPECT_NE(svg.find("P6 Robot walking towards goal"), std::string::npos);
  const auto bad =
      dir.file("bad-color.yaml", "base: paper\nplaces:\n  P2: { activity: search, color: blue }\n");
  EXPECT_NE(error_of(bad).find("bad-color.yaml:3:34: error: [mission] place P2: 'color' is "
                               "\"#rrggbb\""),
            std::string::npos)
      << error_of(bad);
}

TEST(MissionBase, ACycleOrADeepChainIsRefused) {
  const pfnav::testing::TempDir dir;
  const auto self = dir.file("self.yaml", "base: self.yaml\n");
  EXPECT_NE(error_of(self).find("leads back to a mission that names it"), std::string::npos)
      << error_of(self);
  dir.file("a.yaml", "base: b.yaml\n");
  const auto b = dir.file("b.yaml", "base: a.yaml\n");
  EXPECT_NE(error_of(b).find("leads back"), std::string::npos) << error_of(b);
  dir.file("c0.yaml", "base: robust\n");
  for (int i = 1; i <= 10; ++i)
    dir.file("c" + std::to_string(i) + ".yaml", "base: c" + std::to_string(i - 1) + ".yaml\n");
  EXPECT_NO_THROW(read_mission_file(dir.path("c6.yaml")));
  EXPECT_NE(error_of(dir.path("c10.yaml")).find("chains more than 8"), std::string::npos);
}

}  // namespace
}  // namespace pfnav::supervisor
