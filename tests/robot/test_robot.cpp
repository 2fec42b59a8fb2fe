// The simulated body: the IR curve, its fold-back, noise and hold; the camera's pixel counts
// against the paper's eq. 1 and occlusion; determinism by seed; a noise-free walk of known
// primitives ends at the computed pose; bumps, knocking the target down, falls; body files.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "pfnav/robot/body.hpp"

namespace pfnav::robot {
namespace {

constexpr double kPi = std::numbers::pi;

BodyParams body(const char* name) {
  return read_body_file(std::string(PFNAV_SOURCE_DIR) + "/models/" + name + ".yaml");
}

world::World open_world() {
  return world::World("open", 4.0, 2.0, {}, {{3.8, 1.0}, 0.026, 0.29, "red"}, {0.5, 1.0, 0.0});
}

TEST(IrSensor, FollowsTheSharpCurveWithItsFoldBack) {
  EXPECT_NEAR(sharp_voltage(0.5), 1.784 * std::pow(0.5, -0.4215) - 1.11, 1e-12);
  EXPECT_NEAR(sharp_voltage(1.5), 0.394, 0.01);  // datasheet: 0.4 V typical at 150 cm
  EXPECT_GT(sharp_voltage(0.15), 2.7);           // the peak
  EXPECT_LT(sharp_voltage(0.10), sharp_voltage(0.15));
  EXPECT_NEAR(sharp_voltage(0.05), 1.0, 0.1);  // falls toward 1 V at 5 cm
  // Fold-back: something at 8 cm reads like something at about 38 cm.
  EXPECT_NEAR(sharp_voltage(0.08), sharp_voltage(0.38), 0.05);
  for (double x = 0.16; x < 1.5; x += 0.01) EXPECT_GT(sharp_voltage(x), sharp_voltage(x + 0.01));
}

TEST(IrSensor, ReadsRawCountsWithNoiseAndHolds) {
  const auto p = body("bioloid").ir;
  const auto w = open_world();
  IrArray ir(p);
  Rng rng(5);
  const world::Pose pose{1.0, 1.0, kPi / 2};  // facing the wall 1 m away (0.92 m from the sensor)
  const double expected = ir.counts(sharp_voltage(1.0 - p.mount_offset_m));
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double c = ir.read(w, pose, true, k * 0.04, &rng)[0];
    sum += c;
    sum2 += c * c;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, expected, 1.0);
  EXPECT_NEAR(sd / mean, 0.015, 0.003);  // 1.5 % relative noise
  // Within one period the reading is held.
  IrArray held(p);
  const auto a = held.read(w, pose, true, 10.0, &rng);
  EXPECT_EQ(held.read(w, pose, true, 10.02, &rng), a);
  EXPECT_NE(held.read(w, pose, true, 10.05, &rng), a);
}

TEST(Camera, PixelCountsFollowEquationOneWithinTenPercent) {
  const auto ideal = body("bioloid-ideal").camera;
  Camera camera(ideal);
  const auto w = open_world();
  for (double d = 20; d <= 130; d += 5) {
    const world::Pose pose{3.8 - d / 100, 1.0, 0.0};
    const auto frame = camera.capture(w, pose, 0.0, true, nullptr);
    ASSERT_EQ(frame.count, 1) << d;
    const double expected = std::pow((d + 10.96) / 905.5, 1 / -0.4162);
    EXPECT_NEAR(frame.regions[0].pixels / expected, 1.0, 0.10) << d << " cm";
    EXPECT_NEAR(frame.regions[0].cx, 80.0, 0.5);
  }
}

TEST(Camera, SeesNothingWhenTheTargetIsHiddenOrOutOfView) {
  Camera camera(body("bioloid-ideal").camera);
  const world::World hidden("hidden", 4.0, 2.0,
                            {{{{2.0, 0.8}, {2.1, 0.8}, {2.1, 1.2}, {2.0, 1.2}}, "box", {}}},
                            {{3.0, 1.0}, 0.026, 0.29, "red"}, {0.5, 1.0, 0.0});
  EXPECT_EQ(camera.capture(hidden, {1.0, 1.0, 0.0}, 0.0, true, nullptr).count, 0);
  // Half hidden: fewer pixels than in the open.
  const auto open = camera.capture(hidden, {2.5, 1.0, 0.0}, 0.0, true, nullptr);
  ASSERT_EQ(open.count, 1);
  const world::World half("half", 4.0, 2.0,
                          {{{{2.6, 0.95}, {2.7, 0.95}, {2.7, 1.0}, {2.6, 1.0}}, "box", {}}},
                          {{3.0, 1.0}, 0.026, 0.29, "red"}, {0.5, 1.0, 0.0});
  const auto partly = camera.capture(half, {2.5, 1.0, 0.0}, 0.0, true, nullptr);
  ASSERT_EQ(partly.count, 1);
  EXPECT_LT(partly.regions[0].pixels, 0.8 * open.regions[0].pixels);
  const auto w = open_world();
  EXPECT_EQ(camera.capture(w, {3.0, 1.0, kPi}, 0.0, true, nullptr).count, 0);   // behind
  EXPECT_EQ(camera.capture(w, {3.0, 1.0, kPi}, kPi, true, nullptr).count, 1);   // panned round
  EXPECT_EQ(camera.capture(w, {3.0, 1.0, 0.0}, 0.0, false, nullptr).count, 0);  // knocked down
}

TEST(Camera, BearingComesFromTheCentroid) {
  Camera camera(body("bioloid-ideal").camera);
  const auto w = open_world();
  // The target 20° to the left of the camera's axis appears left of the centre.
  const double a = 20 * kPi / 180;
  const world::Pose pose{3.8 - std::cos(a), 1.0 - std::sin(a), 0.0};
  const auto f = camera.capture(w, pose, 0.0, true, nullptr);
  ASSERT_EQ(f.count, 1);
  EXPECT_NEAR(std::atan((80 - f.regions[0].cx) / camera.focal_px()), a, 0.01);
}

std::vector<world::Pose> run(std::uint64_t seed) {
  const auto w = open_world();
  Body b(body("bioloid"), w, seed);
  std::vector<world::Pose> poses;
  for (int k = 0; k < 40; ++k) {
    b.execute({k % 3 == 0 ? Motion::kTurnLeft : Motion::kWalkMedium, 30});
    if (b.fallen()) b.execute({Motion::kGetUp});
    b.sense();
    poses.push_back(b.pose());
  }
  return poses;
}

TEST(Body, TheSameSeedGivesTheSameTrajectoryBitForBit) {
  const auto a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Bit for bit on purpose: -0.0 against 0.0 would be a difference too.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof a[i]), 0) << i;
  }
  EXPECT_NE(a.back().x, c.back().x);
}

TEST(Body, ANoiseFreeWalkEndsAtTheComputedPose) {
  const auto w = open_world();
  Body b(body("bioloid-ideal"), w, 1);
  b.execute({Motion::kWalkLong});       // +0.30 along x
  b.execute({Motion::kTurnLeft, 90});   // heading 90°
  b.execute({Motion::kWalkMedium});     // +0.15 along y
  b.execute({Motion::kTurnRight, 45});  // heading 45°
  b.execute({Motion::kWalkShort});      // +0.05 along 45°
  b.execute({Motion::kTurnAround});     // heading -135°
  const double s = 0.05 / std::sqrt(2.0);
  EXPECT_NEAR(b.pose().x, 0.5 + 0.30 + s, 1e-9);
  EXPECT_NEAR(b.pose().y, 1.0 + 0.15 + s, 1e-9);
  EXPECT_NEAR(b.pose().heading, -135 * kPi / 180, 1e-9);
  const auto& m = b.params().motion;
  EXPECT_NEAR(
      b.time_s(),
      (8 + 4 + 1) * m.step_s + 90 / m.turn_deg_per_s + 45 / m.turn_deg_per_s + m.turn_around_s,
      1e-9);
}

TEST(Body, BumpsStopAWalkAndTheTargetCanBeKnockedDown) {
  const auto w = open_world();
  Body b(body("bioloid-ideal"), w, 1);
  for (int k = 0; k < 20 && !b.execute({Motion::kWalkLong}).bumped; ++k) {
  }
  // Stopped against the target: body edge to target within a few mm.
  const double gap = 3.8 - b.pose().x - 0.10 - 0.026;
  EXPECT_GE(gap, 0.0);
  EXPECT_LT(gap, 0.01);
  EXPECT_TRUE(b.target_standing());
  EXPECT_TRUE(b.execute({Motion::kKnockDown}).knocked_down);
  EXPECT_FALSE(b.target_standing());
  EXPECT_EQ(b.sense().camera.count, 0);
}

TEST(Body, FallsHappenAndGettingUpIsTheOnlyWayOn) {
  const auto w = open_world();
  auto p = body("bioloid");
  p.noise.fall_per_step = 1.0;  // certain
  Body b(p, w, 3);
  const auto o = b.execute({Motion::kWalkShort});
  EXPECT_TRUE(o.fell);
  EXPECT_TRUE(b.fallen());
  EXPECT_TRUE(b.execute({Motion::kWalkShort}).refused);
  EXPECT_GT(b.execute({Motion::kGetUp}).duration_s, 0.0);
  EXPECT_FALSE(b.fallen());
}

TEST(BodyFile, BadValuesNameTheirLine) {
  try {
    read_body("motion:\n  walk_long_m: far\n", "b.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.yaml:2:16: error: [body] 'motion.walk_long_m' must be "
                                         "a number, not 'far'"),
              std::string::npos)
        << e.what();
  }
  try {
    read_body("noise:\n  step_sigmaa: 0.1\n", "b.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown body parameter 'noise.step_sigmaa'"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace pfnav::robot
