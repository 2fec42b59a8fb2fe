// The supervisor: guards, activities (against a scripted robot), mission files, the control
// loop on the paper's and the robust net (a fall and a lost link through the fault places and
// back), and whole simulated missions.

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>

#include "activities/walks.hpp"  // remembered_clearance (src/supervisor/src)
#include "map_moves.hpp"         // the map navigator's moves (src/supervisor/src)
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/pnml.hpp"
#include "pfnav/robot/sensors.hpp"
#include "pfnav/simulation/replay.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/supervisor.hpp"

namespace pfnav::supervisor {
namespace {

const std::string kModels = std::string(PFNAV_SOURCE_DIR) + "/models/";

// A robot whose frames the test writes: IR ranges in cm, the target's pixels and column (or
// none), fallen and link flags; it records the commands it gets.
class ScriptedRobot final : public RobotPort {
 public:
  double front = 120, left = 120, right = 120;
  double pixels = 0, cx = 80;
  bool fallen = false, link = true;
  double front_when_turned = -1;  // what the front beam reads after a turn (< 0: the same)
  bool fall_on_next_walk = false;
  bool knock_works = true;
  bool answer_lost = false;        // knocks are refused (the link gave up on the answer)
  bool answer_lost_knocks = true;  // and yet the robot knocked the target down
  std::vector<robot::Command> commands;

  robot::Outcome execute(const robot::Command& c) override {
    commands.push_back(c);
    robot::Outcome o;
    o.duration_s = 1;
    time_ += 1;
    if (fallen && c.motion != robot::Motion::kGetUp) {
      o.refused = true;
      return o;
    }
    if (c.motion == robot::Motion::kGetUp) fallen = false;
    if (c.motion == robot::Motion::kPanCamera) pan_ = c.angle_deg;
    const bool turn = c.motion == robot::Motion::kTurnLeft || c.motion == robot::Motion::kTurnRight;
    if (turn && front_when_turned >= 0) front = front_when_turned;
    const bool walk = c.motion == robot::Motion::kWalkShort ||
                      c.motion == robot::Motion::kWalkMedium ||
                      c.motion == robot::Motion::kWalkLong;
    if (walk && fall_on_next_walk) {
      fall_on_next_walk = false;
      fallen = o.fell = true;
    }
    if (walk) o.moved_m = 0.1;
    if (walk && !fallen && pixels > 0) pixels = 4000;  // now close: eq. 1 gives 17.7 cm
    if (c.motion == robot::Motion::kKnockDown && answer_lost) {
      if (answer_lost_knocks) {
        pixels = 0;
        front = 120;
      }
      o.refused = true;
      return o;
    }
    if (c.motion == robot::Motion::kKnockDown && knock_works) o.knocked_down = true;
    return o;
  }
  robot::SensorFrame sense() override {
    robot::SensorFrame f;
    f.time_s = time_;
    f.pan_deg = pan_;
    f.fallen = fallen;
    robot::IrArray ir(robot::IrParams{});
    const auto counts = [&](double cm) { return ir.counts(robot::sharp_voltage(cm / 100)); };
    f.ir_adc = {counts(front), counts(left), counts(right)};
    if (pixels > 0 && !fallen) {
      f.camera.count = 1;
      f.camera.regions[0].color = 1;
      f.camera.regions[0].pixels = static_cast<std::uint16_t>(pixels);
      f.camera.regions[0].cx = cx;
    }
    return f;
  }
  double time_s() const override { return time_; }
  bool link_ok() const override { return link; }

 private:
  double time_ = 0, pan_ = 0;
};

struct Harness {
  ScriptedRobot robot;
  Variables vars;
  perception::IrCalibration ir = perception::read_ir_calibration(kModels + "ir-calibration.csv");
  navigation::WallFollower nav{fuzzy::read_fll_file(kModels + "wall-follower.fll")};
  robot::CameraParams camera;
  Context ctx{robot, vars, nav, ir, camera, 0.5 * 160 / std::tan(37.0 * M_PI / 180)};
};

std::unique_ptr<Activity> activity(const std::string& name,
                                   std::map<std::string, std::vector<double>> params = {}) {
  return shipped_activities().make({"P", name, std::move(params), {}, "m.yaml", ""}, "m.yaml");
}

TEST(Guards, EvaluateOverTheVariables) {
  Variables v;
  Guard g("target_visible && centered == 0", v, "m.yaml", {3, 7});
  EXPECT_FALSE(g.holds());
  v[Var::kTargetVisible] = 1;
  EXPECT_TRUE(g.holds());
  v[Var::kCentered] = 1;
  EXPECT_FALSE(g.holds());
  Guard h("abs(target_bearing) < 6 || front < 30", v, "m.yaml", {});
  v[Var::kFront] = 100;
  v[Var::kTargetBearing] = -10;
  EXPECT_FALSE(h.holds());
  v[Var::kTargetBearing] = -5;
  EXPECT_TRUE(h.holds());
}

TEST(Guards, AnUnknownNameIsAnErrorNamingIt) {
  Variables v;
  try {
    Guard g("target_visibel", v, "m.yaml", {12, 7});
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("m.yaml:12:7: error: [mission] guard 'target_visibel': unknown name "
                     "'target_visibel' (known: time, front"),
              std::string::npos)
        << m;
  }
  EXPECT_THROW(Guard("front <", v, "m.yaml", {}), InputError);
}

TEST(Activities, SearchSweepsTheCameraUntilTheTargetShows) {
  Harness h;
  auto search = activity("search", {{"sweep_deg", {0, 40, -40}}});
  search->enter(h.ctx);
  search->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kSweepDone], 0);
  h.robot.pixels = 654;  // seen at the next angle
  search->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kTargetVisible], 1);
  EXPECT_NEAR(h.ctx.target_distance_cm, 50, 0.2);
  EXPECT_NEAR(h.ctx.target_bearing_deg, 40, 1e-9);
  ASSERT_EQ(h.robot.commands.size(), 2u);
  EXPECT_EQ(h.robot.commands[1].angle_deg, 40);
  h.robot.pixels = 0;
  search->enter(h.ctx);
  for (int k = 0; k < 3; ++k) search->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kSweepDone], 1);
  EXPECT_EQ(h.robot.commands.back().angle_deg, 0);  // back to the front
}

TEST(Activities, TurnFocusAndDistance) {
  Harness h;
  h.robot.pixels = 155;
  h.robot.cx = 80 - h.ctx.focal_px * std::tan(20 * M_PI / 180);  // 20° to the left
  h.ctx.look();
  activity("turn_to_goal")->step(h.ctx);
  // The turn goes in pieces of at most 10°, sensed after each, and adds up to the bearing.
  ASSERT_EQ(h.robot.commands.size(), 2u);
  for (const auto& c : h.robot.commands) {
    EXPECT_EQ(c.motion, robot::Motion::kTurnLeft);
    EXPECT_NEAR(c.angle_deg, 10, 0.01);
  }
  EXPECT_EQ(h.ctx.stats.motions, 1);  // one motion for the statistics
  EXPECT_NEAR(h.ctx.heading, 20 * M_PI / 180, 1e-9);
  EXPECT_EQ(h.vars[Var::kTurnDone], 1);
  auto focus = activity("focus", {{"tolerance_deg", {6}}});
  focus->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kCentered], 0);  // the scripted robot did not really turn
  h.robot.cx = 80;
  focus->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kCentered], 1);
  activity("compute_distance")->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kTaskSelected], 1);
  EXPECT_NEAR(h.vars[Var::kTargetDistance], 100, 0.3);
}

TEST(Activities, WalkToGoalStepsReachesOrReportsABlockedPath) {
  Harness h;
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}});
  h.ctx.look();
  h.ctx.target_distance_cm = 100;
  walk->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  EXPECT_EQ(h.robot.commands.back().motion, robot::Motion::kWalkLong);
  EXPECT_EQ(h.vars[Var::kStepDone], 1);
  h.vars.clear_outcomes();
  h.robot.front = 35;  // an obstacle before the target
  h.ctx.look();
  walk->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kBlocked], 1);
  EXPECT_GT(h.ctx.ignore_target_moves, 0);
  h.vars.clear_outcomes();
  h.ctx.target_distance_cm = 18;
  walk->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kReached], 1);
}

// The paper's approach (guarded: 0): the walk eq. 1 allows, whatever the front beam sees.
TEST(Activities, AnUnguardedWalkToTheGoalIgnoresWhatIsAhead) {
  Harness h;
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}, {"guarded", {0}}});
  h.robot.front = 35;  // an obstacle before the target
  h.ctx.look();
  for (const auto& [distance, motion] :
       std::vector<std::pair<double, robot::Motion>>{{100, robot::Motion::kWalkLong},
                                                     {40, robot::Motion::kWalkMedium},
                                                     {30, robot::Motion::kWalkShort}}) {
    h.vars.clear_outcomes();
    h.ctx.target_distance_cm = distance;
    walk->step(h.ctx);
    ASSERT_FALSE(h.robot.commands.empty());
    EXPECT_EQ(h.robot.commands.back().motion, motion) << distance;
    EXPECT_EQ(h.vars[Var::kStepDone], 1);
    EXPECT_EQ(h.vars[Var::kBlocked], 0);
  }
  EXPECT_EQ(h.ctx.ignore_target_moves, 0);
  EXPECT_THROW(activity("walk_to_goal", {{"guarded", {2}}}), InputError);
}

// The paper's change of direction (guarded: 0): the FIS's turn, then its walk length as the
// nearest walk, with the front beam reading a wall right ahead.
TEST(Activities, AnUnguardedChangeOfDirectionWalksAsTheFisSays) {
  Harness h;
  auto change = activity("change_direction", {{"turn_deg", {30}}, {"guarded", {0}}});
  h.ctx.turn_piece_deg = 30;  // as the paper mission: one turn page loop
  h.robot.front = h.ctx.edge_cm + 2;
  h.ctx.look();
  h.ctx.pending = {navigation::Action::kTurnRight, 24};
  change->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 2u);  // no scan, no turn away, no reflex
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnRight);
  EXPECT_DOUBLE_EQ(h.robot.commands[0].angle_deg, 30);
  EXPECT_EQ(h.robot.commands[1].motion, robot::Motion::kWalkLong);
  EXPECT_EQ(h.vars[Var::kDirectionDone], 1);
  h.robot.commands.clear();
  h.ctx.pending = {navigation::Action::kTurnAround, 12};
  change->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 2u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnAround);
  EXPECT_EQ(h.robot.commands[1].motion, robot::Motion::kWalkMedium);
}

TEST(Activities, WithLoopVisitsZeroNoLoopIsEverBroken) {
  Harness h;
  auto explore = activity("explore", {{"loop_visits", {0}}, {"search_every", {1000}}});
  h.ctx.look();
  for (int k = 0; k < 300; ++k) explore->step(h.ctx);  // the same cell, again and again
  EXPECT_EQ(h.ctx.loops_broken, 0);
}

TEST(Activities, OneKnockWithoutApproachStepsIsThePapersKnock) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {1}}, {"approach_steps", {0}}});
  h.robot.knock_works = false;
  h.robot.front = h.ctx.edge_cm + 12;  // out of the arm's reach: the default would step closer
  h.ctx.look();
  h.ctx.target_distance_cm = h.robot.front;
  knock->enter(h.ctx);
  knock->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 1u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kKnockDown);
  EXPECT_STREQ(h.ctx.finished, "knock_failed");
}

TEST(Activities, WalksStayClearOfRememberedCornersAndScanFirst) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}, {"scan_deg", {20}}});
  h.ctx.look();
  h.ctx.target_distance_cm = 100;
  // A corner 25 cm ahead and 8 cm to the left: the front beam does not see it, the body would
  // hit it. Remembered, it allows only a short walk.
  h.ctx.memory.record(0.25, 0.08, h.ctx.stats.motions);
  walk->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  EXPECT_EQ(h.robot.commands.back().motion, robot::Motion::kWalkShort);
  // Without it, the walk first scans ±20° (in 10° pieces: 2 + 4 + 2), then goes long.
  Harness g;
  g.ctx.memory = navigation::ObstacleMemory(6);
  g.ctx.look();
  g.ctx.target_distance_cm = 100;
  g.vars.clear_outcomes();
  walk->step(g.ctx);
  ASSERT_EQ(g.robot.commands.size(), 9u);
  double turned = 0;
  for (std::size_t k = 0; k < 8; ++k) {
    const auto& c = g.robot.commands[k];
    turned += c.motion == robot::Motion::kTurnLeft ? c.angle_deg : -c.angle_deg;
  }
  EXPECT_NEAR(turned, 0, 1e-9);
  EXPECT_EQ(g.robot.commands.back().motion, robot::Motion::kWalkLong);
}

// With obstacle_memory_edges, a turn piece from a hit to an open reading remembers the hit
// object's edge between the two rays, where no beam looked.
TEST(Activities, AnEdgeSeenBetweenTwoPiecesOfATurnIsRemembered) {
  std::array<std::size_t, 2> remembered{};
  std::array<double, 2> travel{};
  for (const bool edges : {false, true}) {
    Harness h;
    h.ctx.memory = navigation::ObstacleMemory(6);
    h.ctx.memory_edges = edges;
    h.robot.front = 40;  // something 40 cm ahead of the sensor
    h.ctx.look();
    h.robot.front = 120;  // 10° to the left, nothing
    h.ctx.command({robot::Motion::kTurnLeft, 10});
    remembered[edges] = h.ctx.memory.size();
    // A thin probe (2 cm) 5° left, between the two rays: it passes the hit (3 cm off its
    // axis); the hit object's edge, where it may reach, stops it.
    travel[edges] =
        h.ctx.memory
            .clearance({h.ctx.x, h.ctx.y, 5 * M_PI / 180}, 0.02, 0, 10.0, h.ctx.stats.motions)
            .travel_m;
  }
  EXPECT_EQ(remembered[0], 1u);  // the hit alone (the open reading and the sides are far)
  EXPECT_GT(remembered[1], 1u);
  EXPECT_EQ(travel[0], 10.0);
  EXPECT_NEAR(travel[1], 0.40 - 0.06 - 0.02, 0.01);
}

TEST(Activities, AWalkToTheGoalStepsRoundARememberedCorner) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}});
  h.ctx.look();
  h.ctx.target_distance_cm = 100;
  // A corner just ahead on the left, in the body's way: not even a short walk passes it. The
  // walk turns 20° right (in two sensed pieces), walks on, and is not blocked.
  h.ctx.memory.record(0.15, 0.10, h.ctx.stats.motions);
  walk->step(h.ctx);
  ASSERT_GE(h.robot.commands.size(), 3u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnRight);
  EXPECT_EQ(h.robot.commands[1].motion, robot::Motion::kTurnRight);
  EXPECT_NEAR(h.robot.commands[0].angle_deg + h.robot.commands[1].angle_deg, 20, 1e-9);
  EXPECT_NE(h.robot.commands.back().motion, robot::Motion::kTurnRight);
  EXPECT_EQ(h.vars[Var::kStepDone], 1);
  EXPECT_EQ(h.vars[Var::kBlocked], 0);
  EXPECT_EQ(h.ctx.ignore_target_moves, 0);
}

// The map's estimate jumps when the particles are resampled; the body does not move. The
// memory's points are kept by odometry alone, so a corner the beams saw stays where it is
// relative to the body, and so does a target given in the estimate's frame.
TEST(Activities, TheMemoryKeepsItsCornersRelativeToTheBodyWhenTheEstimateJumps) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  h.ctx.memory.record(0.25, 0.08, h.ctx.stats.motions);  // 25 cm ahead, 8 cm to the left
  const auto before = activities::remembered_clearance(h.ctx, 0.0, {});
  ASSERT_LT(before.travel_m, 0.25);
  EXPECT_EQ(before.side, 1);
  h.ctx.x = 1.0;  // the estimate moves and turns: the body stands where it stood
  h.ctx.y = -0.5;
  h.ctx.heading = 1.2;
  const auto after = activities::remembered_clearance(h.ctx, 1.2, {});
  EXPECT_NEAR(after.travel_m, before.travel_m, 1e-9);
  EXPECT_EQ(after.side, 1);
  // Facing 90° right of where the corner is, nothing is in the way.
  EXPECT_GT(activities::remembered_clearance(h.ctx, 1.2 - M_PI / 2, {}).travel_m, 1.0);
  // A point 30 cm ahead in the estimate's frame is 30 cm ahead in the odometry's.
  const auto t = h.ctx.to_odometry(
      navigation::Disk{1.0 + 0.3 * std::cos(1.2), -0.5 + 0.3 * std::sin(1.2), 0.05});
  EXPECT_NEAR(t.x, 0.3, 1e-12);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  EXPECT_EQ(t.radius, 0.05);
  // Walking moves both frames along the body's heading in each.
  h.ctx.command({robot::Motion::kWalkShort, 0});
  EXPECT_GT(h.ctx.odometry.x, 0.0);
  EXPECT_NEAR(h.ctx.odometry.y, 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(h.ctx.y + 0.5, h.ctx.x - 1.0), 1.2, 1e-9);
}

TEST(Activities, NearTheTargetWhatStopsTheWalkIsTheTargetNotACornerToStepRound) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}});
  h.robot.front = h.ctx.edge_cm + 8;  // the beam sees the target 8 cm from the body's edge
  h.ctx.look();
  h.ctx.target_distance_cm = 22;  // 3 cm beyond reach by eq. 1: less than a short walk left
  h.ctx.memory.record(0.15, 0.10, h.ctx.stats.motions);  // its hits, a little to the left
  walk->step(h.ctx);
  EXPECT_TRUE(h.robot.commands.empty());  // no 20° turn and a walk past it, out of sight
  EXPECT_EQ(h.vars[Var::kReached], 1);
  EXPECT_EQ(h.vars[Var::kBlocked], 0);
}

TEST(Activities, WalksInStepsAreShortWalksSensedAfterEachAndStopWhenTheWayCloses) {
  Harness h;
  h.ctx.walk_in_steps = true;
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}});
  h.ctx.look();
  h.ctx.target_distance_cm = 100;
  walk->step(h.ctx);  // open space: a long walk as six short ones
  ASSERT_EQ(h.robot.commands.size(), 6u);
  for (const auto& c : h.robot.commands) EXPECT_EQ(c.motion, robot::Motion::kWalkShort);
  // The same walk, but after the second step something appears 28 cm ahead (12 cm from the
  // body's front edge, less than a short walk and the 10 cm margin): it stops there.
  Harness g;
  struct Closing final : RobotPort {
    ScriptedRobot& inner;
    int walks = 0;
    explicit Closing(ScriptedRobot& r) : inner(r) {}
    robot::Outcome execute(const robot::Command& c) override {
      if (c.motion == robot::Motion::kWalkShort && ++walks == 2) inner.front = 28;
      return inner.execute(c);
    }
    robot::SensorFrame sense() override { return inner.sense(); }
    double time_s() const override { return inner.time_s(); }
    bool link_ok() const override { return true; }
  } closing(g.robot);
  Context ctx{closing, g.vars, g.nav, g.ir, g.camera, g.ctx.focal_px};
  ctx.walk_in_steps = true;
  ctx.look();
  ctx.target_distance_cm = 100;
  walk->step(ctx);
  EXPECT_EQ(closing.walks, 2);
  EXPECT_EQ(g.vars[Var::kStepDone], 1);
}

TEST(Activities, NearTheTargetTheFrontBeamDecidesWhenItIsReached) {
  Harness h;
  auto walk = activity("walk_to_goal", {{"reach_cm", {19}}});
  // Eq. 1 says 24 cm (not yet within reach), but the front beam sees the target 6 cm from the
  // body's edge: a short walk (5 ± 0.75 cm) might touch it; near enough to knock.
  h.robot.front = h.ctx.edge_cm + 6;
  h.ctx.look();
  h.ctx.target_distance_cm = 24;
  walk->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kReached], 1);
  EXPECT_TRUE(h.robot.commands.empty());
  // 9 cm: one short walk is safe.
  h.vars.clear_outcomes();
  h.robot.front = h.ctx.edge_cm + 9;
  h.ctx.look();
  h.ctx.target_distance_cm = 27;
  walk->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 1u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kWalkShort);
}

TEST(Activities, ExploringWalksScanTheirCorridorWhenTheMissionSays) {
  Harness h;
  auto explore = activity("explore");
  auto change = activity("change_direction", {{"turn_deg", {30}}, {"scan_deg", {20}}});
  h.ctx.look();  // all clear: the FIS walks forward, long
  explore->step(h.ctx);
  ASSERT_EQ(h.ctx.pending.action, navigation::Action::kForward);
  change->step(h.ctx);
  // ±20° in 10° pieces (2 + 4 + 2 turns, back to the heading), then the walk.
  ASSERT_EQ(h.robot.commands.size(), 9u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnLeft);
  EXPECT_EQ(h.robot.commands[2].motion, robot::Motion::kTurnRight);
  EXPECT_NE(h.robot.commands.back().motion, robot::Motion::kTurnLeft);
  EXPECT_NE(h.robot.commands.back().motion, robot::Motion::kTurnRight);
}

TEST(Activities, AWalkThatTurnedAwayFromARememberedObstacleScansTheSideItTurnedTo) {
  // The FIS walks forward, long; a remembered point just ahead on the right: turn left 30°
  // (the front beam sweeps the new corridor's right side as it goes), scan the left ±20° and
  // back (2 + 2 pieces), then walk.
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  auto explore = activity("explore");
  auto change = activity("change_direction", {{"turn_deg", {30}}, {"scan_deg", {20}}});
  h.ctx.look();
  h.ctx.memory.record(0.14, -0.08, h.ctx.stats.motions);  // clear of the body turned by 30°
  explore->step(h.ctx);
  ASSERT_EQ(h.ctx.pending.action, navigation::Action::kForward);
  change->step(h.ctx);
  const auto& cs = h.robot.commands;
  ASSERT_EQ(cs.size(), 8u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(cs[k].motion, robot::Motion::kTurnLeft) << k;
  for (std::size_t k = 5; k < 7; ++k) EXPECT_EQ(cs[k].motion, robot::Motion::kTurnRight) << k;
  EXPECT_EQ(cs[7].motion, robot::Motion::kWalkLong);
}

TEST(Activities, AWalkInStepsWidensItsMarginToTheMemoryAsItGoes) {
  // A point 14.5 cm to the left, 25 cm ahead: clear of the body and its 3 cm margin at the
  // start, but each step's drift may bring the body 1 cm nearer. The scripted steps go 10 cm:
  // at the third, with 2 cm more, the point is in the way.
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(12);
  h.ctx.walk_in_steps = true;
  auto explore = activity("explore");
  auto change = activity("change_direction", {{"turn_deg", {30}}});
  h.ctx.look();
  h.ctx.memory.record(0.25, 0.145, h.ctx.stats.motions);
  explore->step(h.ctx);
  ASSERT_EQ(h.ctx.pending.action, navigation::Action::kForward);
  change->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 2u);
  for (const auto& c : h.robot.commands) EXPECT_EQ(c.motion, robot::Motion::kWalkShort);
}

TEST(Activities, ExploreTurnsAwayFromARememberedObstacleTheFisCannotSee) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  auto explore = activity("explore");
  auto change = activity("change_direction", {{"turn_deg", {30}}});
  h.robot.front = h.robot.left = h.robot.right = 120;  // all clear: the FIS walks forward
  h.ctx.look();
  h.ctx.memory.record(0.14, -0.05, h.ctx.stats.motions);  // just ahead, to the right
  explore->step(h.ctx);
  ASSERT_EQ(h.ctx.pending.action, navigation::Action::kForward);
  change->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  for (const auto& c : h.robot.commands) EXPECT_EQ(c.motion, robot::Motion::kTurnLeft);
}

TEST(Activities, ChangeDirectionKeepsTurningTheSameWayUntilItCanWalk) {
  Harness h;
  auto change = activity("change_direction", {{"turn_deg", {30}}, {"same_way_after", {1}}});
  h.robot.front = h.ctx.edge_cm + 8;  // no walk, whichever way it faces (a scripted corner)
  h.ctx.look();
  h.ctx.pending = {navigation::Action::kTurnLeft, 15};
  change->step(h.ctx);
  EXPECT_EQ(h.ctx.unwalked_turn, 1);
  h.robot.commands.clear();
  h.ctx.pending = {navigation::Action::kTurnRight, 15};  // the FIS would undo the turn
  change->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  for (const auto& c : h.robot.commands) EXPECT_EQ(c.motion, robot::Motion::kTurnLeft);
  EXPECT_EQ(h.ctx.unwalked_changes, 2);
  h.robot.front = 120;  // clear at last: it walks, and the FIS has its say again
  h.ctx.look();
  h.robot.commands.clear();
  change->step(h.ctx);
  EXPECT_EQ(h.ctx.unwalked_turn, 0);
  EXPECT_EQ(h.ctx.unwalked_changes, 0);
  h.robot.commands.clear();
  h.robot.front = h.ctx.edge_cm + 8;
  h.ctx.look();
  change->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnRight);
}

TEST(Activities, WithoutSameWayAfterTheFisTurnsAsItLikes) {
  Harness h;
  auto change = activity("change_direction", {{"turn_deg", {30}}});
  h.robot.front = h.ctx.edge_cm + 8;
  h.ctx.look();
  h.ctx.pending = {navigation::Action::kTurnLeft, 15};
  change->step(h.ctx);
  h.robot.commands.clear();
  h.ctx.pending = {navigation::Action::kTurnRight, 15};
  change->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnRight);
}

TEST(Activities, ALoopIsLeftOnlyWhereAWalkCanGo) {
  Harness h;
  h.ctx.memory = navigation::ObstacleMemory(6);
  h.ctx.loops_to_least_visited = true;
  auto explore = activity("explore", {{"loop_visits", {1}}});  // every cell is a loop at once
  h.ctx.look();                                                // all clear to the beams
  // A corner between the beams, just ahead and to the left: forward and 45° left are out.
  h.ctx.memory.record(0.12, 0.08, h.ctx.stats.motions);
  explore->step(h.ctx);
  EXPECT_EQ(h.ctx.loops_broken, 1);
  // Nothing is visited yet, so the smallest turn a walk can take wins: 45° right.
  EXPECT_EQ(h.ctx.pending.action, navigation::Action::kTurnRight);
  EXPECT_DOUBLE_EQ(h.ctx.pending_turn_deg, 45);
}

TEST(Activities, ExploreAsksTheFisAndEverySoOftenForASearch) {
  Harness h;
  auto explore = activity("explore", {{"search_every", {2}}});
  auto change = activity("change_direction", {{"turn_deg", {30}}});
  h.robot.front = 30;  // obstacle ahead, both sides clear: the FIS turns (left, by default)
  h.ctx.look();
  explore->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kFisAction], 1);
  EXPECT_EQ(h.ctx.pending.action, navigation::Action::kTurnLeft);
  change->step(h.ctx);
  ASSERT_FALSE(h.robot.commands.empty());
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kTurnLeft);
  EXPECT_EQ(h.vars[Var::kDirectionDone], 1);
  h.vars.clear_outcomes();
  explore->step(h.ctx);
  change->step(h.ctx);
  h.vars.clear_outcomes();
  explore->step(h.ctx);  // two moves done: search again
  EXPECT_EQ(h.vars[Var::kSearchRequested], 1);
}

TEST(Activities, ABlockedWalkToTheGoalSearchesAgainOnceItsExploringMovesAreDone) {
  // Something 30 cm ahead, the target 100 cm off: blocked. One exploring move (explore_moves),
  // then a search at once, although search_every (4) moves have not passed.
  Harness h;
  auto walk = activity("walk_to_goal", {{"explore_moves", {1}}});
  auto explore = activity("explore");
  auto change = activity("change_direction");
  h.robot.front = 30;
  h.ctx.look();
  h.ctx.target_distance_cm = 100;
  walk->step(h.ctx);
  ASSERT_EQ(h.vars[Var::kBlocked], 1);
  h.vars.clear_outcomes();
  explore->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kSearchRequested], 0);  // the exploring move first
  EXPECT_EQ(h.vars[Var::kFisAction], 1);
  change->step(h.ctx);
  h.vars.clear_outcomes();
  explore->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kSearchRequested], 1);
}

// The exploring moves after a loop break, with the FIS saying turn left (right side close) and
// the front clear: what each of `moves` moves decides.
std::vector<navigation::Action> after_a_loop_break(int escape_moves, int moves) {
  Harness h;
  auto explore = activity(
      "explore", {{"loop_visits", {2}}, {"escape_moves", {static_cast<double>(escape_moves)}}});
  h.robot.front = 100;
  h.robot.right = 25;
  h.ctx.look();
  explore->step(h.ctx);  // the cell's first visit
  h.vars.clear_outcomes();
  explore->step(h.ctx);  // its second: a loop, broken
  EXPECT_EQ(h.ctx.loops_broken, 1);
  std::vector<navigation::Action> decided;
  for (int k = 0; k < moves; ++k) {
    h.ctx.x += 0.3;  // walked on: a new cell each time
    h.vars.clear_outcomes();
    explore->step(h.ctx);
    decided.push_back(h.ctx.pending.action);
  }
  return decided;
}

TEST(Activities, AfterALoopBreakTheRobotWalksOnThatWayForEscapeMoves) {
  const auto fis = after_a_loop_break(0, 1);
  ASSERT_EQ(fis.size(), 1u);
  ASSERT_NE(fis[0], navigation::Action::kForward);  // what the FIS says here
  const auto escaping = after_a_loop_break(2, 3);
  EXPECT_EQ(escaping[0], navigation::Action::kForward);
  EXPECT_EQ(escaping[1], navigation::Action::kForward);
  EXPECT_EQ(escaping[2], fis[0]);  // two moves, then the FIS again
}

TEST(Activities, KnockDownRetriesThenGivesUp) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {2}}});
  h.robot.knock_works = false;
  knock->enter(h.ctx);
  knock->step(h.ctx);  // the scripted target never falls
  ASSERT_EQ(h.robot.commands.size(), 2u);
  EXPECT_EQ(h.robot.commands[1].motion, robot::Motion::kWalkShort);
  knock->step(h.ctx);
  EXPECT_STREQ(h.ctx.finished, "knock_failed");
}

// The commands of one knock that misses, the arm reaching `reach_cm` beyond the body and the
// front beam reading the target `gap_cm` from the body's edge.
std::vector<robot::Command> after_a_missed_knock(double reach_cm, double gap_cm,
                                                 double front_when_turned = -1) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {3}}});
  h.robot.knock_works = false;
  h.ctx.knock_reach_cm = reach_cm;
  h.robot.front = h.ctx.edge_cm + gap_cm;
  h.robot.front_when_turned = front_when_turned;
  knock->enter(h.ctx);
  knock->step(h.ctx);
  return h.robot.commands;
}

// Sums the turns of `commands` from `from` on up to the first other motion (left positive).
double turned_deg(const std::vector<robot::Command>& commands, std::size_t& from) {
  double deg = 0;
  for (; from < commands.size(); ++from) {
    const auto m = commands[from].motion;
    if (m != robot::Motion::kTurnLeft && m != robot::Motion::kTurnRight) break;
    deg += (m == robot::Motion::kTurnLeft ? 1 : -1) * commands[from].angle_deg;
  }
  return deg;
}

TEST(Activities, AKnockThatMissedFarEnoughStepsStraightCloser) {
  // 9 cm read: a 5 cm step (σ 0.75 cm) leaves 4, beyond 3σ: straight.
  const auto commands = after_a_missed_knock(6, 9);
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[1].motion, robot::Motion::kWalkShort);
}

TEST(Activities, AKnockThatMissedNearByStepsCloserAtAnAngleAndFacesTheTargetAgain) {
  // The beam reads it within the 6 cm reach: it is not (noise: the miss proves it beyond), and a
  // straight 5 cm step from 6 cm could touch it. A step at an angle leaves half the reach: from
  // the body's centre 16 cm to the target's near side, 13 cm wanted, so cos φ = (16² + 5² − 13²)
  // / (2·5·16) = 0.7. Then it faces the target again: φ plus the target's bearing from where the
  // walk went (the scripted robot's odometry says 10 cm).
  const auto commands = after_a_missed_knock(6, 5.5, 120);
  std::size_t i = 1;
  const double away = turned_deg(commands, i);
  const double phi = std::acos(0.7);
  EXPECT_NEAR(std::fabs(away), phi * 180 / M_PI, 1e-9);
  ASSERT_LT(i, commands.size());
  EXPECT_EQ(commands[i++].motion, robot::Motion::kWalkShort);
  const double back = turned_deg(commands, i);
  EXPECT_EQ(i, commands.size());
  EXPECT_NEAR(std::fabs(back),
              (phi + std::atan2(10 * std::sin(phi), 16 - 10 * std::cos(phi))) * 180 / M_PI, 1e-9);
  EXPECT_LT(away * back, 0);  // back towards the target
}

TEST(Activities, AKnockThatMissedNearByStepsNowhereWhenNoAngleIsSafe) {
  // Whichever way the body turns the beam reads something 5.5 cm off (a wall), the arm is short
  // (4 cm): no walk at an angle is safe, and a straight one would need 6 cm.
  const auto commands = after_a_missed_knock(4, 5.5);
  for (const auto& c : commands) EXPECT_NE(c.motion, robot::Motion::kWalkShort);
  std::size_t i = 1;
  EXPECT_NEAR(turned_deg(commands, i), 0, 1e-9);  // turned back each time
  EXPECT_EQ(i, commands.size());
}

TEST(Activities, AKnockThatMissedATargetOffTheAxisTurnsToItFirst) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {3}}});
  h.robot.knock_works = false;
  h.robot.pixels = 4000;
  h.robot.cx = 30;  // well left of the image's centre (80)
  knock->enter(h.ctx);
  knock->step(h.ctx);
  ASSERT_GE(h.robot.commands.size(), 2u);
  double turned = 0;  // in 10° pieces (the IR senses between them), and no step
  for (std::size_t i = 1; i < h.robot.commands.size(); ++i) {
    EXPECT_EQ(h.robot.commands[i].motion, robot::Motion::kTurnLeft);
    turned += h.robot.commands[i].angle_deg;
  }
  EXPECT_GT(turned, 15);
  EXPECT_NEAR(turned, h.ctx.target_bearing_deg, 1e-9);
}

TEST(Activities, AKnockThatMissedATargetOffTheAxisAndOutOfReachStepsCloserOnceFacingIt) {
  // Off the axis and, the front beam says once facing it, 9 cm off: both at once, or the last
  // attempt would only turn.
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {2}}});
  h.robot.knock_works = false;
  h.robot.pixels = 4000;
  h.robot.cx = 30;
  h.robot.front_when_turned = h.ctx.edge_cm + 9;
  knock->enter(h.ctx);
  knock->step(h.ctx);
  std::size_t i = 1;
  EXPECT_GT(turned_deg(h.robot.commands, i), 15);
  ASSERT_EQ(i + 1, h.robot.commands.size());
  EXPECT_EQ(h.robot.commands[i].motion, robot::Motion::kWalkShort);
}

TEST(Activities, AKnockWalksFirstToATargetTheFrontBeamSeesOutOfReach) {
  // Eq. 1 says 17.7 cm (4000 pixels) and the beam sees it there, 9 cm off the body: a short
  // walk, no knock (it would only miss and spend an attempt); within the reach, the knock.
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {1}}});
  h.robot.pixels = 4000;
  h.robot.front = h.ctx.edge_cm + 9;
  h.ctx.look();
  knock->enter(h.ctx);
  knock->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 1u);
  EXPECT_EQ(h.robot.commands[0].motion, robot::Motion::kWalkShort);
  h.robot.front = h.ctx.edge_cm + 4;
  h.ctx.look();
  knock->step(h.ctx);
  ASSERT_EQ(h.robot.commands.size(), 2u);
  EXPECT_EQ(h.robot.commands[1].motion, robot::Motion::kKnockDown);
  EXPECT_EQ(h.vars[Var::kKnockedDown], 1);
}

TEST(Activities, AKnockWhoseAnswerTheLinkLostIsNoAttemptAndIsCheckedWhenItIsBack) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {1}}});
  h.robot.knock_works = false;
  h.robot.pixels = 4000;
  h.robot.front = h.ctx.edge_cm + 5;
  h.robot.answer_lost = true;  // the robot knocks it down, the PC never hears so
  knock->enter(h.ctx);
  knock->step(h.ctx);
  EXPECT_EQ(h.ctx.finished, nullptr);  // one attempt, but that one did not count
  EXPECT_EQ(h.vars[Var::kKnockedDown], 0);
  h.robot.answer_lost = false;
  knock->enter(h.ctx);  // back from the hold places
  knock->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kKnockedDown], 1);  // neither the camera nor the beam sees it
  EXPECT_EQ(h.robot.commands.size(), 1u);   // and it was not knocked at again
}

TEST(Activities, AKnockWhoseAnswerWasLostTriesAgainWhenTheTargetStillStands) {
  Harness h;
  auto knock = activity("knock_down", {{"attempts", {2}}});
  h.robot.pixels = 4000;
  h.robot.front = h.ctx.edge_cm + 5;
  h.robot.answer_lost = true;
  h.robot.answer_lost_knocks = false;  // lost before it reached the robot
  knock->enter(h.ctx);
  knock->step(h.ctx);
  h.robot.answer_lost = false;
  knock->enter(h.ctx);
  knock->step(h.ctx);
  EXPECT_EQ(h.vars[Var::kKnockedDown], 1);
  EXPECT_EQ(h.robot.commands.size(), 2u);
}

TEST(Activities, UnknownActivitiesAndParametersAreErrors) {
  EXPECT_THROW(activity("dance"), InputError);
  try {
    activity("search", {{"sweep", {0}}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no parameter 'sweep' (it has min_new_cm, sweep_deg)"),
              std::string::npos)
        << e.what();
  }
}

TEST(MissionFile, EveryPlaceAndTransitionMustBeBound) {
  auto m = read_mission_file(kModels + "mission-paper.yaml");
  m.transitions.pop_back();  // T14
  m.activities.push_back({"P99", "wait", {}, {40, 3}, m.file, ""});
  Harness h;
  try {
    Supervisor s(m, h.ctx);
    FAIL();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("the net has no place 'P99'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("transition T14 (New search requested) has no guard"), std::string::npos)
        << msg;
  }
  EXPECT_THROW(read_mission("net: x.pnml\nplaces: {}\ntransitions: {}\nwhat: 1\n", "m.yaml"),
               InputError);
  const std::string head = "net: x.pnml\nplaces: {}\ntransitions: {}\n";
  EXPECT_EQ(read_mission(head + "obstacle_memory_motions: 6\n", "m.yaml").obstacle_memory_motions,
            6);
  EXPECT_EQ(read_mission_file(kModels + "mission-paper.yaml").obstacle_memory_motions, 0);
  EXPECT_EQ(read_mission_file(resolve_mission("careful")).obstacle_memory_motions, 6);
  try {  // a key twice: which one counts is nobody's guess
    read_mission(head + "fis: a.fll\nfis: b.fll\n", "m.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:5:1: error: [mission] key 'fis' appears twice"),
              std::string::npos)
        << e.what();
  }
  try {
    read_mission(head + "obstacle_memory_motions: 2.5\n", "m.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:4:26: error"), std::string::npos) << e.what();
  }
  const auto careful = read_mission_file(resolve_mission("careful"));
  EXPECT_TRUE(careful.walk_in_steps);
  EXPECT_TRUE(careful.loops_to_least_visited);
  EXPECT_EQ(careful.obstacle_memory_margin_cm, 5);
  EXPECT_TRUE(careful.obstacle_memory_edges);
  EXPECT_NE(careful.fis_path.find("wall-follower-near.fll"), std::string::npos);
  EXPECT_TRUE(read_mission(head + "obstacle_memory_edges: true\n", "m.yaml").obstacle_memory_edges);
  const auto mapped =
      read_mission(head + "map: { cell_cm: 5, extent_m: 6, particles: 80 }\n", "m.yaml");
  EXPECT_TRUE(mapped.map.enabled);
  EXPECT_EQ(mapped.map.cell_cm, 5);
  EXPECT_EQ(mapped.map.extent_m, 6);
  EXPECT_EQ(mapped.map.particles, 80);
  EXPECT_TRUE(read_mission(head + "map: true\n", "m.yaml").map.enabled);
  EXPECT_FALSE(read_mission(head + "map: false\n", "m.yaml").map.enabled);
  const auto paper = read_mission_file(kModels + "mission-paper.yaml");
  EXPECT_FALSE(paper.map.enabled);
  EXPECT_FALSE(paper.walk_in_steps);
  EXPECT_FALSE(paper.loops_to_least_visited);
  EXPECT_EQ(paper.obstacle_memory_margin_cm, 3);
  for (const char* bad :
       {"walk_in_steps: often\n", "obstacle_memory_margin_cm: -1\n", "loop_break: spin\n",
        "obstacle_memory_edges: maybe\n", "map: { cell_cm: 0.1 }\n", "map: { particles: 2.5 }\n",
        "map: { zoom: 2 }\n", "map: [1, 2]\n", "map: { cell_cm: 1, extent_m: 40 }\n",
        "map: { cell_cm: 1, extent_m: 11 }\n"}) {
    try {
      read_mission(head + bad, "m.yaml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("m.yaml:4:"), std::string::npos) << e.what();
    }
  }
}

// The paper's net, driven by the scripted robot through a whole mission: the target ahead at
// 50 cm, walking up to it, knocking it down.
TEST(Supervisor, RunsThePapersNetToTheEnd) {
  Harness h;
  const auto m = read_mission_file(kModels + "mission-paper.yaml");
  Supervisor s(m, h.ctx);
  h.robot.pixels = 654;  // 50 cm straight ahead
  for (int cycles = 0; s.cycle() && cycles < 100; ++cycles) {
  }
  EXPECT_STREQ(h.ctx.finished, "target_knocked_down");
  std::vector<std::string> fired;
  for (auto t : s.fired()) fired.push_back(s.net().transition(t).id);
  // Search, turn, focus, distance, walk (long), search again, ..., reached, knocked down.
  // (The walk brings the scripted target to 17.7 cm, within reach.)
  const std::vector<std::string> expected = {"T1", "T2", "T3", "T6", "T7", "T8",
                                             "T2", "T3", "T6", "T7", "T9", "T10"};
  EXPECT_EQ(fired, expected);
}

TEST(Supervisor, AFallGoesThroughTheRobustNetsFaultPlaceAndBack) {
  Harness h;
  const auto m = read_mission_file(kModels + "mission-robust.yaml");
  Supervisor s(m, h.ctx);
  h.robot.pixels = 654;
  h.robot.fall_on_next_walk = true;
  std::vector<std::string> fired;
  for (int k = 0; k < 60 && s.cycle(); ++k) {
  }
  for (auto t : s.fired()) fired.push_back(s.net().transition(t).id);
  const auto at = std::find(fired.begin(), fired.end(), "T19");  // fell while walking to goal
  ASSERT_NE(at, fired.end()) << ::testing::PrintToString(fired);
  EXPECT_EQ(*(at + 1), "T23");  // got up
  EXPECT_EQ(*(at + 2), "T2");   // and searched again
  EXPECT_STREQ(h.ctx.finished, "target_knocked_down");
}

TEST(Supervisor, ALostLinkHoldsStillAndResumesTheSameActivity) {
  Harness h;
  const auto m = read_mission_file(kModels + "mission-robust.yaml");
  Supervisor s(m, h.ctx);
  s.cycle();  // T1: searching
  h.robot.link = false;
  const auto before = h.robot.commands.size();
  s.cycle();  // the search still steps once, then the link-loss guard wins
  const std::string lost = s.net().transition(s.fired().back()).id;
  EXPECT_EQ(s.net().transition(s.fired().back()).name, "Link lost while searching");
  const auto held = h.robot.commands.size();
  s.cycle();
  s.cycle();
  EXPECT_EQ(h.robot.commands.size(), held);  // holding: no motion at all
  EXPECT_GT(held, before);
  h.robot.link = true;
  s.cycle();
  EXPECT_EQ(s.net().transition(s.fired().back()).name, "Link back while searching");
  EXPECT_EQ(s.net().place(s.current_place()).id, "P2");
}

TEST(Simulation, ANoiseFreeMissionInTheEmptyArenaFiresTheExpectedSequence) {
  RunOptions o;
  o.mission = "paper";
  o.world = "empty";
  o.body = "bioloid-ideal";
  const auto r = run_mission(o);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.outcome, "target_knocked_down");
  EXPECT_EQ(r.collisions, 0);
  std::string fired;
  for (const auto& t : r.fired) fired += (fired.empty() ? "" : " ") + t;
  std::string expected = "T1";
  for (int k = 0; k < 8; ++k) expected += " T2 T3 T6 T7" + std::string(k < 7 ? " T8" : "");
  expected += " T9 T10";
  EXPECT_EQ(fired, expected);
  // Conformance, independently: the sequence fires in the net from its initial marking.
  const auto net = petri::read_pnml_file(kModels + "supervisor-paper.pnml");
  EXPECT_FALSE(petri::fire_sequence(net, r.fired).error.has_value());
}

TEST(Simulation, NoiseFreeConfig1CompletesAndTheSameSeedRepeats) {
  RunOptions o;
  o.world = "config1";
  o.body = "bioloid-ideal";
  const auto a = run_mission(o);
  EXPECT_TRUE(a.success) << a.outcome;
  RunOptions n;
  n.world = "config1";
  n.seed = 5;
  const auto b = run_mission(n), c = run_mission(n);
  EXPECT_EQ(b.fired, c.fired);
  EXPECT_EQ(b.sim_time_s, c.sim_time_s);
  EXPECT_EQ(b.path_m, c.path_m);
  EXPECT_NE(run_json(b).find("\"world\":\"config1\""), std::string::npos);
}

TEST(Replay, ALoggedRunReplaysWithTheSameDecisionsAndATamperedOneNamesTheCycle) {
  const std::string log = ::testing::TempDir() + "/run_" + std::to_string(::getpid()) + ".jsonl";
  RunOptions o;
  o.world = "config2";
  o.seed = 4;
  o.faults = "paper";
  o.log_path = log;
  const auto r = run_mission(o);
  const auto replayed = replay_log(log);
  EXPECT_TRUE(replayed.matches) << replayed.mismatch;
  EXPECT_EQ(replayed.cycles, r.cycles);
  EXPECT_EQ(replayed.outcome, r.outcome);
  // Change what the front IR read in cycle 30: the supervisor then decides otherwise there or
  // soon after, and the replay says where.
  std::vector<std::string> lines;
  {
    std::ifstream in(log);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_GT(lines.size(), 40u);
  const std::string tampered = log + ".tampered";
  {
    std::ofstream out(tampered);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      std::string l = lines[k];
      if (k >= 30) {
        const auto at = l.find("\"ir_adc\":[");
        if (at != std::string::npos) l.replace(at, 10, "\"ir_adc\":[900,");  // something very close
      }
      out << l << "\n";
    }
  }
  const auto bad = replay_log(tampered);
  EXPECT_FALSE(bad.matches);
  EXPECT_EQ(bad.mismatch.rfind("cycle ", 0), 0u) << bad.mismatch;
  std::ofstream(log + ".junk") << "{\"pfnav_log\": 1, \"mission\": \"nope\"}\nnot json\n";
  EXPECT_THROW(replay_log(log + ".junk"), InputError);
}

TEST(Replay, TheCarefulMissionReplaysToo) {
  // Its memory, walks in steps and loop breaking come from the mission file in replay as well.
  const std::string log =
      ::testing::TempDir() + "/careful_" + std::to_string(::getpid()) + ".jsonl";
  RunOptions o;
  o.mission = "careful";
  o.world = "config2";
  o.seed = 7;
  o.log_path = log;
  const auto r = run_mission(o);
  EXPECT_GT(r.loops_broken, 0);
  const auto replayed = replay_log(log);
  EXPECT_TRUE(replayed.matches) << replayed.mismatch;
  EXPECT_EQ(replayed.cycles, r.cycles);
  EXPECT_EQ(replayed.outcome, r.outcome);
}

TEST(MissionRun, StepsACycleAtATimeAndFiresByHand) {
  RunOptions o;
  o.body = "bioloid-ideal";
  MissionRun run(o);
  EXPECT_FALSE(run.finished());
  EXPECT_EQ(nlohmann::json::parse(run.state_json())["cycle"], 0);
  EXPECT_THROW(run.fire("T99"), InputError);
  EXPECT_FALSE(run.fire("T2"));  // not enabled: the token is in P1
  EXPECT_TRUE(run.fire("T1"));   // the operator's instruction, before the activity says so
  EXPECT_EQ(run.result().fired, std::vector<std::string>{"T1"});
  ASSERT_TRUE(run.step());
  const auto state = nlohmann::json::parse(run.state_json());
  for (const char* key : {"cycle", "time_s", "place", "true_pose", "believed_pose", "senses",
                          "variables", "marking", "fired", "fis", "commands"})
    EXPECT_TRUE(state.contains(key)) << key;
  EXPECT_EQ(state["place"], "P2");
  EXPECT_EQ(run.result().outcome, "running");
  while (run.step()) {
  }
  EXPECT_TRUE(run.finished());
  EXPECT_EQ(run.result().outcome, "target_knocked_down");
  EXPECT_FALSE(run.fire("T1"));  // the mission has ended
}

// The map navigator walks only over floor its beams have crossed across the body's whole
// width: the costmap keeps the body off what the beams found, not off what they missed. Before
// any reading only the footprint is known; one beam straight ahead frees a line, not the
// corridor; a sweep of the front beam over ±70° (readings of a wall 80 cm away) frees the
// corridor, and the walk may go its whole look-ahead.
TEST(MapMoves, AWalkGoesOnlyOverFloorTheBeamsHaveCrossed) {
  Harness h;
  mapping::MapSpec spec;
  spec.grid = {0.04, 4.0};
  spec.particles = 1;
  spec.particle_maps = false;
  h.ctx.map = std::make_unique<mapping::Mapper>(spec, mapping::MotionNoiseModel{0, 0, 0, 0, 0}, 1);
  h.ctx.map->start(h.ctx.radius_m);
  h.ctx.navigate_by_map = true;
  const navigation::Disk no_target{};
  EXPECT_LT(map_room_cm(h.ctx, 0, no_target), 5);
  const auto front = [&](double deg) {
    h.ctx.map->turned(0);  // a frame counts after a motion
    h.ctx.map->sensed({mapping::Beam{deg * M_PI / 180, h.ctx.ir_offset_m, 0.8}, mapping::Beam{},
                       mapping::Beam{}});
  };
  front(0);
  EXPECT_LT(map_room_cm(h.ctx, 0, no_target), 5) << "one line is not the body's width";
  for (double deg = -70; deg <= 70; deg += 2) front(deg);
  EXPECT_NEAR(map_room_cm(h.ctx, 0, no_target), 40, 1e-9);
  // Facing 90° to the left, the floor the sweep crossed is behind the body's side.
  EXPECT_LT(map_room_cm(h.ctx, M_PI / 2, no_target), 15);
}

}  // namespace
}  // namespace pfnav::supervisor
