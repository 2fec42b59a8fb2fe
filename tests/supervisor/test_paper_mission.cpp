// models/mission-paper.yaml is the paper's controller and nothing else: every key it uses is
// pinned here, and each one the paper does not give is listed on docs/paper-reproduction.md.
// And the simulated RC-100 link that the paper's failure causes go through.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "rc100_channel.hpp"  // the simulated stock link (src/simulation/src)

namespace pfnav::supervisor {
namespace {

const std::string kRoot = std::string(PFNAV_SOURCE_DIR) + "/";

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PaperMission, UsesOnlyThePinnedKeys) {
  const YAML::Node root = YAML::LoadFile(kRoot + "models/mission-paper.yaml");
  std::set<std::string> top;
  for (const auto& kv : root) top.insert(kv.first.as<std::string>());
  const std::set<std::string> pinned_top = {
      "name",           "net",    "fis",        "fis_semantics", "last_turn_rule", "time_limit_s",
      "turn_piece_deg", "places", "transitions"};
  EXPECT_EQ(top, pinned_top);
  // Each place: its activity and exactly these parameters.
  const std::map<std::string, std::pair<std::string, std::set<std::string>>> pinned_places = {
      {"P1", {"wait", {}}},
      {"P2", {"search", {"sweep_deg"}}},
      {"P3", {"turn_to_goal", {}}},
      {"P4", {"focus", {"tolerance_deg"}}},
      {"P5", {"compute_distance", {}}},
      {"P6", {"walk_to_goal", {"reach_cm", "guarded", "explore_moves"}}},
      {"P7", {"knock_down", {"attempts", "approach_steps"}}},
      {"P8", {"done", {}}},
      {"P9", {"explore", {"search_every", "loop_visits"}}},
      {"P10", {"change_direction", {"turn_deg", "guarded"}}}};
  std::map<std::string, std::pair<std::string, std::set<std::string>>> places;
  for (const auto& kv : root["places"]) {
    auto& [activity, parameters] = places[kv.first.as<std::string>()];
    if (kv.second.IsScalar()) {
      activity = kv.second.as<std::string>();
      continue;
    }
    for (const auto& p : kv.second) {
      const auto k = p.first.as<std::string>();
      if (k == "activity")
        activity = p.second.as<std::string>();
      else
        parameters.insert(k);
    }
  }
  EXPECT_EQ(places, pinned_places);

  // What the pinned values mean once read: the paper's FIS semantics and last-turn rule; no
  // memory, steps, map; the extras switched off.
  const auto m = read_mission_file(kRoot + "models/mission-paper.yaml");
  EXPECT_EQ(m.name, "paper");
  EXPECT_TRUE(m.fis_paper_semantics);
  EXPECT_TRUE(m.last_turn_rule);
  EXPECT_EQ(m.obstacle_memory_motions, 0);
  EXPECT_FALSE(m.obstacle_memory_edges);
  EXPECT_FALSE(m.walk_in_steps);
  EXPECT_FALSE(m.map.enabled);
  EXPECT_FALSE(m.navigate_by_map);
  const auto value = [&](const std::string& place, const std::string& key) {
    for (const auto& b : m.activities)
      if (b.place == place) return b.parameters.at(key).at(0);
    return -1.0;
  };
  EXPECT_EQ(value("P6", "guarded"), 0);
  EXPECT_EQ(value("P6", "explore_moves"), 0);
  EXPECT_EQ(value("P7", "attempts"), 1);
  EXPECT_EQ(value("P7", "approach_steps"), 0);
  EXPECT_EQ(value("P9", "loop_visits"), 0);
  EXPECT_EQ(value("P10", "guarded"), 0);
}

// Every value the paper does not give (marked [needed] in the file) is named on the page with
// its reason.
TEST(PaperMission, EveryValueThePaperDoesNotGiveIsListedOnTheReproductionPage) {
  const auto page = text_of(kRoot + "docs/paper-reproduction.md");
  for (const char* key : {"time_limit_s", "turn_piece_deg", "sweep_deg", "tolerance_deg",
                          "reach_cm", "attempts", "search_every", "turn_deg", "wall-follower.fll"})
    EXPECT_NE(page.find(std::string("`") + key), std::string::npos) << key;
  const auto file = text_of(kRoot + "models/mission-paper.yaml");
  std::size_t needed = 0;
  for (auto at = file.find("[needed]"); at != std::string::npos; at = file.find("[needed]", at + 1))
    ++needed;
  EXPECT_EQ(needed, 9u);
}

std::string profile_file(const std::string& name, const std::string& yaml) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("pfnav-test-faults-" + name + "-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

double stat(const RunResult& r, const std::string& name) {
  for (const auto& [k, v] : r.link)
    if (k == name) return v;
  return -1;
}

TEST(SimulatedLink, AFaultProfileSaysHowTheLinkLosesPackets) {
  const auto f = parse_fault_profile(
      "name: x\nlink: { loss: 0.03, outage_every_s: 10, outage_s: 1.5, status_timeout_s: 12 }\n",
      "f.yaml");
  EXPECT_TRUE(f.link.enabled);
  EXPECT_DOUBLE_EQ(f.link.loss, 0.03);
  EXPECT_DOUBLE_EQ(f.link.outage_every_s, 10);
  EXPECT_DOUBLE_EQ(f.link.outage_s, 1.5);
  EXPECT_DOUBLE_EQ(f.link.status_timeout_s, 12);
  EXPECT_FALSE(parse_fault_profile("name: y\n", "f.yaml").link.enabled);
  for (const char* bad :
       {"link: { loss: 1.5 }\n", "link: { outage_s: -1 }\n", "link: { jitter: 2 }\n", "link: 3\n",
        "link: { status_timeout_s: 0 }\n", "link: { outage_every_s: 0.001 }\n",
        "link: { loss: .nan }\n", "link: { loss: often }\n"}) {
    try {
      parse_fault_profile(bad, "f.yaml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("f.yaml:1:"), std::string::npos) << e.what();
    }
  }
}

TEST(SimulatedLink, ALinkThatLosesEverythingLeavesTheRobotStandingAndCostsTheTimeouts) {
  RunOptions o;
  o.mission = "paper";
  o.world = "config1";
  o.faults = profile_file("all-lost", "name: all-lost\nlink: { loss: 1 }\n");
  const auto r = run_mission(o);
  std::filesystem::remove(o.faults);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "timeout");
  EXPECT_EQ(r.collisions, 0);
  EXPECT_DOUBLE_EQ(r.path_m, 0);  // no command ever reached the body
  EXPECT_GT(stat(r, "commands_lost"), 0);
  EXPECT_EQ(stat(r, "statuses_lost"), 0);
  // Each lost command costs the wait for its motion's status: twice its nominal duration and a
  // second (robot::status_wait_s), never the 15 s of the longest; at least 1 s, so the number
  // of commands fits in the time.
  EXPECT_GE(r.sim_time_s, 900);
  EXPECT_GT(stat(r, "commands_lost"), 900 / 15 + 3);
  EXPECT_LE(stat(r, "commands_lost"), 900 / 1 + 3);
}

// A fallen robot refuses its walks; over the RC-100 link the refusal arrives as a status, and
// the PC's dead reckoning must not move by the walks' nominal lengths.
TEST(SimulatedLink, ARefusedWalkMovesNothingInTheDeadReckoning) {
  RunOptions o;
  o.mission = "paper";
  o.world = "config1";
  o.faults = profile_file("falls-at-once",
                          "name: falls-at-once\nfalls: { per_step: 1 }\nlink: { loss: 0 }\n");
  const auto r = run_mission(o);
  std::filesystem::remove(o.faults);
  EXPECT_EQ(r.falls, 1);
  EXPECT_EQ(r.outcome, "timeout");  // the paper's net cannot get up
  EXPECT_LT(r.pose_error_m, 0.5);
}

// A fall whose status packet is lost: the robot refuses every command after it, and each
// refusal that arrives tells the PC it lies on the floor; the robust net gets it up (T23).
// Without that, a run whose fall status was lost refused its way to the time limit.
TEST(SimulatedLink, AFallWhoseStatusIsLostIsLearntFromTheRefusals) {
  RunOptions o;
  o.world = "config1";  // the robust mission: it has the get-up places
  o.faults =
      profile_file("lost-falls", "name: lost-falls\nfalls: { per_step: 1 }\nlink: { loss: 0.5 }\n");
  int got_up = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    o.seed = seed;
    const auto r = run_mission(o);
    ASSERT_GE(r.falls, 1) << seed;
    got_up += std::count(r.fired.begin(), r.fired.end(), "T23") > 0;
  }
  std::filesystem::remove(o.faults);
  EXPECT_EQ(got_up, 8);
}

TEST(SimulatedLink, ThePcWaitsForAStatusAsLongAsTheMotionShouldTake) {
  const robot::MotionTimes m;
  EXPECT_DOUBLE_EQ(robot::nominal_duration_s(m, {robot::Motion::kWalkShort, 0}), m.step_s);
  EXPECT_DOUBLE_EQ(robot::nominal_duration_s(m, {robot::Motion::kWalkLong, 0}),
                   std::round(m.walk_long_m / m.step_m) * m.step_s);
  EXPECT_DOUBLE_EQ(robot::nominal_duration_s(m, {robot::Motion::kTurnLeft, 30}),
                   30 / m.turn_deg_per_s);
  EXPECT_DOUBLE_EQ(robot::status_wait_s(m, {robot::Motion::kWalkShort, 0}, 15), 2 * m.step_s + 1);
  EXPECT_DOUBLE_EQ(robot::status_wait_s(m, {robot::Motion::kGetUp, 0}, 15), 15);  // the longest
  // In missions over a lossy link, every wait is at most the longest one: most runs succeed,
  // the losses cost seconds, not quarter minutes (with this profile 85 of 100 runs in config1,
  // `pfnav batch --world config1 --faults F --runs 100`; one run alone is a matter of luck).
  RunOptions o;
  o.world = "config1";
  o.faults = profile_file("waits", "name: waits\nlink: { loss: 0.2, status_timeout_s: 15 }\n");
  int succeeded = 0;
  double lost = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    o.seed = seed;
    const auto r = run_mission(o);
    succeeded += r.success;
    lost += stat(r, "commands_lost") + stat(r, "statuses_lost");
  }
  std::filesystem::remove(o.faults);
  EXPECT_GT(lost, 0);
  EXPECT_GE(succeeded, 3);
}

TEST(SimulatedLink, LossesAndOutagesAreReproducibleBySeedAndCounted) {
  RunOptions o;
  o.mission = "paper";
  o.world = "config1";
  o.faults =
      profile_file("lossy", "name: lossy\nlink: { loss: 0.05, outage_every_s: 20, outage_s: 3 }\n");
  o.seed = 7;
  const auto a = run_mission(o), b = run_mission(o);
  o.seed = 8;
  const auto c = run_mission(o);
  std::filesystem::remove(o.faults);
  EXPECT_EQ(a.fired, b.fired);
  EXPECT_EQ(a.link, b.link);
  EXPECT_NE(a.fired, c.fired);
  EXPECT_GT(stat(a, "lost"), 0);
  EXPECT_GT(stat(a, "outages"), 0);
  EXPECT_GT(stat(a, "commands_lost") + stat(a, "statuses_lost"), 0);
  EXPECT_LT(stat(a, "lost"), stat(a, "packets"));
}

// Over the stock link a pan is sent again when its status is lost (it goes to an absolute angle:
// twice is as once), and the PC takes the camera to point where the last status it got says.
// Taking every pan asked for as made, the PC's angle was wrong after each lost command (a fifth
// of them here); now only when three sends in a row lose a packet.
TEST(SimulatedLink, ThePcKnowsWhereTheCameraPointsThoughPansAreLost) {
  auto setup = load_setup(RunOptions{});
  robot::Body body(setup.body, setup.world, 3);
  SimulatedLink link;
  link.enabled = true;
  link.loss = 0.2;
  Rc100Channel channel(body, link, 3);
  int wrong = 0;
  constexpr int kPans = 400;
  for (int k = 0; k < kPans; ++k) {
    channel.execute({robot::Motion::kPanCamera, k % 2 == 0 ? 40.0 : -40.0});
    wrong += std::fabs(channel.sense().pan_deg - body.pan_rad() * 180 / M_PI) > 1e-6;
  }
  EXPECT_LT(wrong, kPans / 12) << "the PC's pan differs from the camera's";
}

}  // namespace
}  // namespace pfnav::supervisor
