// The map navigator end to end: with the true map (the oracle) it finds the target in generated
// arenas of every kind; a log of a map-navigated run replays (with and without the oracle) and
// one whose map learned differently does not; a robot whose camera never sees the target
// searches the whole arena and ends with target_not_found instead of running into the time
// limit; --oracle-map needs a mission map.

#include <gtest/gtest.h>
#include <cmath>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/simulation/replay.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "pfnav/world/generator.hpp"
#include "support/temp_dir.hpp"

namespace pfnav::supervisor {
namespace {

const std::string kModels = std::string(PFNAV_SOURCE_DIR) + "/models/";

using pfnav::testing::TempDir;

TEST(MapNavigation, WithTheTrueMapItFindsTheTargetInGeneratedArenas) {
  TempDir dir;
  int successes = 0, runs = 0;
  for (const auto kind :
       {world::WorldKind::kRooms, world::WorldKind::kPartition, world::WorldKind::kHall,
        world::WorldKind::kMaze, world::WorldKind::kClutter}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      RunOptions o;
      o.mission = kModels + "mission-map.yaml";
      o.world = dir.file("w.yaml", world::generate_world({kind, seed, 0, 0, 0.10}));
      o.seed = seed;
      o.oracle_map = true;
      const auto r = run_mission(o);
      successes += r.success;
      ++runs;
      EXPECT_TRUE(r.success) << world::world_kind_name(kind) << " seed " << seed << ": "
                             << r.outcome;
      EXPECT_GE(r.pose_error_m, 0);
      EXPECT_LT(r.pose_error_m, 0.3) << world::world_kind_name(kind) << " seed " << seed;
    }
  }
  EXPECT_GE(successes, runs - 1);
}

// The walk to a seen target follows the planned path where it bends (round a door's edge):
// with the true map and a noise-free body, arenas with doors are crossed without touching
// anything, and some walks to the target turn off the line to it first (a P6 cycle that turns
// by 12° or more before it walks; the corridor scan turns there and back, netting nothing).
// Measured on 600 held-out arenas with the body's noise it leaves 2 % more runs collision-free
// (docs/navigation.md).
TEST(MapNavigation, TheWalkToTheTargetFollowsThePlanRoundWhatIsInTheWay) {
  TempDir dir;
  int bends = 0;
  for (const auto kind : {world::WorldKind::kRooms, world::WorldKind::kPartition}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      RunOptions o;
      o.mission = kModels + "mission-map.yaml";
      o.world = dir.file("w.yaml", world::generate_world({kind, seed, 0, 0, 0.10}));
      o.body = "bioloid-ideal";
      o.seed = seed;
      o.oracle_map = true;
      o.log_path = dir.file("run.jsonl", "");
      const auto r = run_mission(o);
      const auto name = std::string(world::world_kind_name(kind)) + " seed " + std::to_string(seed);
      EXPECT_TRUE(r.success) << name << ": " << r.outcome;
      EXPECT_EQ(r.collisions, 0) << name;
      std::ifstream log(o.log_path);
      for (std::string line; std::getline(log, line);) {
        const auto cycle = nlohmann::json::parse(line);
        if (cycle.value("place", "") != "P6" || !cycle.contains("commands")) continue;
        double turned = 0;
        for (const auto& c : cycle["commands"]) {
          const auto motion = c["motion"].get<std::string>();
          if (motion.rfind("walk", 0) == 0) {
            bends += std::fabs(turned) >= 12;
            break;
          }
          if (motion == "turn_left") turned += c["angle_deg"].get<double>();
          if (motion == "turn_right") turned -= c["angle_deg"].get<double>();
        }
      }
    }
  }
  // 13 on 2026-12-25; a straight walk with only the memory's 20° deflections made 1.
  EXPECT_GE(bends, 5);
}

TEST(MapNavigation, MapNavigatedRunsReplay) {
  TempDir dir;
  for (const bool oracle : {false, true}) {
    RunOptions o;
    o.mission = kModels + "mission-map.yaml";
    o.world = "config1";
    o.seed = 5;
    o.oracle_map = oracle;
    o.log_path = dir.file(oracle ? "oracle.jsonl" : "own.jsonl", "");
    const auto r = run_mission(o);
    const auto replayed = replay_log(o.log_path);
    EXPECT_TRUE(replayed.matches) << (oracle ? "oracle: " : "own map: ") << replayed.mismatch;
    EXPECT_EQ(replayed.outcome, r.outcome);
  }
  // A log whose map learned differently (one more change than the run made) is another run.
  RunOptions o;
  o.mission = kModels + "mission-map.yaml";
  o.world = "config1";
  o.seed = 5;
  o.log_path = dir.file("tampered.jsonl", "");
  run_mission(o);
  std::ifstream log(o.log_path);
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"updates\":", text.find('\n', text.find('\n') + 1));
  ASSERT_NE(at, std::string::npos);
  const auto digits = at + std::string("\"updates\":").size();
  text.insert(digits, "9");  // a digit more: another count
  const auto path = dir.file("tampered-2.jsonl", text);
  const auto replayed = replay_log(path);
  EXPECT_FALSE(replayed.matches);
  EXPECT_NE(replayed.mismatch.find("the map changed"), std::string::npos) << replayed.mismatch;
}

// The compact map the monitor serves: one character a cell over the part with evidence.
TEST(MapNavigation, TheMapIsServedOneCharacterACell) {
  RunOptions o;
  o.mission = "map";
  o.world = "config2";
  MissionRun run(o);
  for (int k = 0; k < 40 && run.step(); ++k) {
  }
  const auto j = nlohmann::json::parse(run.map_json());
  const auto cells = j.at("cells").get<std::string>();
  ASSERT_GT(j.at("columns").get<int>(), 10);
  EXPECT_EQ(cells.size(), static_cast<std::size_t>(j["columns"].get<int>() * j["rows"].get<int>()));
  EXPECT_EQ(cells.find_first_not_of("?.,#"), std::string::npos);
  EXPECT_NE(cells.find('#'), std::string::npos);  // walls seen
  EXPECT_NE(cells.find('.'), std::string::npos);  // floor crossed
  EXPECT_DOUBLE_EQ(j.at("cell_m").get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(j.at("frame")[0].get<double>(), run.world().start().x);
  // The start is free floor: the cell under the corner-relative origin.
  const auto& corner = j.at("corner");
  const int c = static_cast<int>(std::floor(-corner[0].get<double>() / 0.04));
  const int r = static_cast<int>(std::floor(-corner[1].get<double>() / 0.04));
  const char at_start = cells[static_cast<std::size_t>(r * j["columns"].get<int>() + c)];
  EXPECT_TRUE(at_start == '.' || at_start == ',') << at_start;
  // The exploration goals are free cells of the box; the plan is a chain of neighbouring cells.
  ASSERT_FALSE(j.at("goals").empty());
  for (const auto& goal : j["goals"]) {
    const int gc = goal[0].get<int>(), gr = goal[1].get<int>();
    ASSERT_TRUE(gc >= 0 && gr >= 0 && gc < j["columns"].get<int>() && gr < j["rows"].get<int>());
    const char cell = cells[static_cast<std::size_t>(gr * j["columns"].get<int>() + gc)];
    EXPECT_TRUE(cell == '.' || cell == ',') << cell;
  }
  const auto& plan = j.at("plan");
  for (std::size_t k = 1; k < plan.size(); ++k)
    EXPECT_LE(std::hypot(plan[k][0].get<double>() - plan[k - 1][0].get<double>(),
                         plan[k][1].get<double>() - plan[k - 1][1].get<double>()),
              0.04 * std::sqrt(2.0) + 1e-9);
  // Serving the map changes nothing in the run: the same steps after it as without.
  MissionRun twin(o);
  for (int k = 0; k < 40 && twin.step(); ++k) {
  }
  for (int k = 0; k < 20 && run.step() && twin.step(); ++k)
    EXPECT_EQ(run.state_json(), twin.state_json());
  RunOptions robust;
  robust.mission = "robust";
  EXPECT_EQ(MissionRun(robust).map_json(), "null");
}

// A batch reads its files once (RunOptions::inputs): each run built from them is the run that
// reads them itself, whatever ran before it from the same inputs.
TEST(MapNavigation, RunsFromFilesReadOnceAreTheRunsThatReadThem) {
  RunOptions o;
  o.mission = "map";
  o.world = "config2";
  o.faults = "paper";
  RunOptions shared = o;
  shared.inputs = load_inputs(o);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    o.seed = shared.seed = seed;
    const auto alone = run_mission(o), read_once = run_mission(shared);
    EXPECT_EQ(run_json(alone), run_json(read_once)) << seed;
  }
}

TEST(MapNavigation, AnArenaSearchedWithoutSeeingTheTargetEndsTheRun) {
  TempDir dir;
  // The bioloid body with a camera that filters out every region: the target is never seen.
  std::ifstream in(kModels + "bioloid.yaml");
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = body.find("min_pixels: 4");
  ASSERT_NE(at, std::string::npos);
  body.replace(at, 13, "min_pixels: 60000");
  RunOptions o;
  o.mission = kModels + "mission-map.yaml";
  o.world = "empty";
  o.body = dir.file("blind.yaml", body);
  o.oracle_map = true;
  // Times over a few seeds: one run's search may be lucky or not either way.
  const auto total_time = [&o] {
    double total = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      o.seed = seed;
      const auto r = run_mission(o);
      EXPECT_FALSE(r.success);
      EXPECT_EQ(r.outcome, "target_not_found") << seed;
      EXPECT_LT(r.sim_time_s, 900);
      total += r.sim_time_s;
    }
    return total;
  };
  const double skipping = total_time();
  // The map mission's search skips the pans whose floor the camera has searched (min_new_cm):
  // without that, the same search looks again and again and takes longer.
  std::ifstream mission_in(kModels + "mission-map.yaml");
  std::string mission((std::istreambuf_iterator<char>(mission_in)),
                      std::istreambuf_iterator<char>());
  ASSERT_NE(mission.find(", min_new_cm: "), std::string::npos);
  mission = std::regex_replace(mission, std::regex(", min_new_cm: [0-9.]+"), "");
  mission = std::regex_replace(mission, std::regex("\\bnet: "), "net: " + kModels);
  mission = std::regex_replace(mission, std::regex("\\bfis: "), "fis: " + kModels);
  o.mission = dir.file("look-always.yaml", mission);
  EXPECT_GT(total_time(), skipping * 1.15);
}

TEST(MapNavigation, OverTheStockLinkTheMapFollowsTheNominalWalks) {
  // The RC-100 status has no step count and no measured distance: the localizer moves each walk
  // by its nominal length (with the step noise). It once did not move at all: the estimate
  // stayed at the start and the map piled up there.
  TempDir dir;
  RunOptions o;
  o.mission = kModels + "mission-map.yaml";
  o.world = "config1";
  o.faults = dir.file("link.yaml",
                      "name: link-only\n"
                      "link: { loss: 0, outage_every_s: 0, outage_s: 0, status_timeout_s: 15 }\n");
  std::vector<double> errors;
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    o.seed = seed;
    const auto r = run_mission(o);
    successes += r.success;
    errors.push_back(r.pose_error_m);
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_GE(successes, 5);
  EXPECT_LT(errors[errors.size() / 2], 0.6);
}

TEST(MapNavigation, TheOracleNeedsAMissionMap) {
  RunOptions o;
  o.mission = "robust";
  o.oracle_map = true;
  try {
    run_mission(o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--oracle-map needs a mission that keeps a map"),
              std::string::npos)
        << e.what();
  }
}

TEST(MapNavigation, TheMissionFileSaysWhatNavigates) {
  TempDir dir;
  const std::string head =
      "net: " + kModels + "supervisor-paper.pnml\nplaces: {}\ntransitions: {}\n";
  try {
    read_mission(head + "navigator: map\n", "m.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a 'map:' block"), std::string::npos) << e.what();
  }
  try {
    read_mission(head + "navigator: compass\n", "m.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:4:12: error"), std::string::npos) << e.what();
  }
  const auto m = read_mission(head + "navigator: map\nmap: true\n", "m.yaml");
  EXPECT_TRUE(m.navigate_by_map);
  EXPECT_TRUE(m.map.enabled);
  EXPECT_TRUE(m.map.particle_maps);  // one map for each particle unless told
  EXPECT_FALSE(read_mission(head + "map: { maps: shared }\n", "m.yaml").map.particle_maps);
  for (const auto& [text, message] :
       {std::pair{"map: { maps: some }\n", "m.yaml:4:14: error: [mission] 'map.maps' is shared"},
        std::pair{"map: { particles: 5000, extent_m: 40, cell_cm: 4 }\n",
                  "the particles' maps would take more than 256 MB"}}) {
    try {
      read_mission(head + text, "m.yaml");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(read_mission(head, "m.yaml").navigate_by_map);
}

}  // namespace
}  // namespace pfnav::supervisor
