// Whole missions over a link (in process, loopback UDP, a serial pseudo-terminal), with every
// fault kind; a lost link through the robust net's hold places; the robot's watchdog.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "link_test_util.hpp"
#include "pfnav/link/emulator.hpp"
#include "pfnav/link/link_faults.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/link/rc100_link.hpp"
#include "pfnav/link/wire.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/replay.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::link {
namespace {

using std::chrono::milliseconds;

constexpr double kSpeed = 25;  // the emulator runs 25× faster than real time

struct LinkedRun {
  supervisor::RunResult result;
  LinkStats pc;
  EmulatorStats robot;
};

// A mission from `pc` to an emulator serving `robot_end` on a thread.
LinkedRun run_over(Transport& pc, Transport& robot_end, std::uint64_t seed,
                   const std::string& mission = "robust", const std::string& world = "config1",
                   const std::string& log = "") {
  supervisor::RunOptions o;
  o.mission = mission;
  o.world = world;
  o.log_path = log;
  o.seed = seed;
  const auto setup = supervisor::load_setup(o);
  robot::Body body(setup.body, setup.world, seed);
  EmulatorOptions eo;
  eo.speed = kSpeed;
  RobotEmulator emulator(robot_end, body, eo);
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.serve(stop); });
  LinkedRobot linked(pc, LinkOptions{}.scaled(kSpeed));
  LinkedRun run;
  if (linked.connect(milliseconds(2000))) {
    o.robot = &linked;
    run.result = supervisor::run_mission(o);
  }
  stop.store(true);
  serving.join();
  run.pc = linked.stats();
  run.robot = emulator.stats();
  return run;
}

TEST(LinkedMission, InProcessWithoutFaultsIsTheSameMissionAsInSimulation) {
  auto [pc, robot] = make_inproc_pair();
  const auto run = run_over(*pc, *robot, 1);
  EXPECT_TRUE(run.result.success) << run.result.outcome;
  EXPECT_EQ(run.pc.frames_missed, 0u);  // nothing lost (a busy machine may still retransmit)
  EXPECT_EQ(run.robot.stale, 0u);       // (its duplicates are the PC's status polls)
  EXPECT_EQ(run.pc.commands, run.robot.commands);
  EXPECT_GT(run.result.motions, 10);
}

TEST(LinkedMission, OverLoopbackUdp) {
  auto [robot, port] = test::bind_udp_robot();
  auto pc = open_transport("udp://127.0.0.1:" + std::to_string(port), Role::kPc);
  const auto run = run_over(*pc, *robot, 2);
  EXPECT_TRUE(run.result.success) << run.result.outcome;
  EXPECT_EQ(run.pc.commands, run.robot.commands);
}

TEST(LinkedMission, OverASerialPseudoTerminal) {
  test::Pty pty;
  auto robot = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  test::FdTransport pc(pty.master);
  const auto run = run_over(pc, *robot, 3);
  EXPECT_TRUE(run.result.success) << run.result.outcome;
  EXPECT_EQ(run.pc.crc_errors, 0u);
}

TEST(LinkedMission, SurvivesEveryFaultKindInBothDirections) {
  auto [a, b] = make_inproc_pair();
  const auto harsh = read_link_faults("harsh");
  FaultyTransport pc(std::move(a), harsh, 11, kSpeed), robot(std::move(b), harsh, 12, kSpeed);
  const auto run = run_over(pc, robot, 4);
  EXPECT_TRUE(run.result.success) << run.result.outcome;
  // Each kind happened, and was handled: corrupted frames rejected on both sides, commands
  // retransmitted, duplicates not executed twice.
  EXPECT_GT(pc.stats().corrupted + robot.stats().corrupted, 0u);
  EXPECT_GT(run.pc.crc_errors + run.pc.header_errors + run.pc.dropped_bytes, 0u);
  EXPECT_GT(run.robot.crc_errors + run.robot.dropped_bytes, 0u);
  EXPECT_GT(run.pc.retransmissions, 0u);
  EXPECT_GT(run.pc.frames_missed, 0u);  // the robot's frames lost, seen as sequence gaps
  EXPECT_GT(pc.stats().duplicated + robot.stats().duplicated, 0u);
  EXPECT_GT(pc.stats().reordered + robot.stats().reordered, 0u);
  // Never more executions than commands (late copies of old commands are not run again).
  EXPECT_LE(run.robot.commands, run.pc.commands);
}

TEST(LinkedMission, ShortOutagesAreRiddenThroughLongOnesGoThroughTheHoldPlaces) {
  auto [a, b] = make_inproc_pair();
  // Outages of 12 s (robot time) every 20 s on average, in both directions: longer than the
  // PC waits for a command (8 s), so the supervisor sees the link lost. Where the outages fall
  // depends on the threads' timing, and so does the path: the open arena, where every path
  // succeeds, keeps the outcome the link's alone.
  const auto outages =
      parse_link_faults("name: outages\noutage: { every_s: 20, duration_s: 12 }\n", "test");
  FaultyTransport pc(std::move(a), outages, 21, kSpeed), robot(std::move(b), outages, 22, kSpeed);
  const auto log = ::testing::TempDir() + "/outages.log";
  const auto run = run_over(pc, robot, 5, "robust", "empty", log);
  EXPECT_TRUE(run.result.success) << run.result.outcome;
  EXPECT_GT(run.pc.link_losses, 0u);
  EXPECT_GT(run.pc.given_up, 0u);
  // The robust net's "link lost" transitions are the even ones from T24 to T42, each followed
  // (after the hold) by its "link back".
  const auto& fired = run.result.fired;
  int lost = 0, back = 0;
  for (const auto& t : fired) {
    const int n = std::stoi(t.substr(1));
    if (n >= 24 && n <= 43) ++(n % 2 == 0 ? lost : back);
  }
  EXPECT_GT(lost, 0);
  EXPECT_EQ(lost, back);
  // The log keeps whether the link was up with each frame: its replay holds where the run did.
  const auto replay = supervisor::replay_log(log);
  EXPECT_TRUE(replay.matches) << replay.mismatch;
}

TEST(Rc100Mission, TheStockRobotisPacketsCarryAWholeMissionOverASerialLine) {
  test::Pty pty;
  auto robot_end = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  test::FdTransport pc(pty.master);
  supervisor::RunOptions o;
  o.seed = 6;
  const auto setup = supervisor::load_setup(o);
  robot::Body body(setup.body, setup.world, o.seed);
  Rc100Emulator emulator(*robot_end, body, kSpeed);
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.serve(stop); });
  Rc100Robot robot(pc, setup.body.motion, kSpeed);
  ASSERT_TRUE(robot.connect(milliseconds(2000)));
  o.robot = &robot;
  const auto r = supervisor::run_mission(o);
  stop.store(true);
  serving.join();
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_EQ(robot.rejected(), 0u);
  EXPECT_GT(emulator.commands(), 10u);
}

TEST(Rc100Mission, StatusPacketsCarryTheOutcome) {
  robot::Outcome o;
  o.duration_s = 2.5;
  o.bumped = o.fell = true;
  const auto w = rc100_status_word(o);
  EXPECT_EQ(w >> 12, PFL_RC100_STATUS);
  const auto back = rc100_outcome(w);
  EXPECT_DOUBLE_EQ(back.duration_s, 2.5);
  EXPECT_TRUE(back.bumped);
  EXPECT_TRUE(back.fell);
  EXPECT_FALSE(back.slipped);
}

// The status of a fall may be lost; the refusals that follow tell the PC the robot lies down.
TEST(Rc100Mission, ARefusedStatusSaysTheRobotIsDown) {
  auto [pc_end, robot_end] = make_inproc_pair();
  supervisor::RunOptions o;
  const auto setup = supervisor::load_setup(o);
  Rc100Robot robot(*pc_end, setup.body.motion, kSpeed);
  const auto answer = [&](const robot::Outcome& outcome) {
    std::uint8_t p[PFL_RC100_SIZE];
    pfl_rc100_encode(rc100_status_word(outcome), p);
    robot_end->send(p);
  };
  robot::Outcome refused;
  refused.refused = true;
  answer(refused);
  EXPECT_TRUE(robot.execute({robot::Motion::kWalkShort}).refused);
  EXPECT_TRUE(robot.sense().fallen);
  answer(robot::Outcome{});
  EXPECT_FALSE(robot.execute({robot::Motion::kGetUp}).refused);
  EXPECT_FALSE(robot.sense().fallen);
}

TEST(Watchdog, TheRobotStopsWithinItsTimeoutWhenThePcGoesAway) {
  auto [pc, robot_end] = make_inproc_pair();
  supervisor::RunOptions o;
  const auto setup = supervisor::load_setup(o);
  robot::Body body(setup.body, setup.world, 1);
  RobotEmulator emulator(*robot_end, body, {});  // real time, 500 ms watchdog
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.serve(stop); });
  // A session, then a long walk (8 steps of 0.8 s), then the PC says nothing more.
  pfl_decoder d;
  pfl_decoder_init(&d);
  std::array<std::uint8_t, 512> buffer;
  pfl_frame f{};
  pfl_pack_hello(42, &f);
  FrameBytes bytes;
  pc->send(encode(f, bytes));
  std::uint32_t session = 0;
  const auto hello_sent = std::chrono::steady_clock::now();
  while (session == 0 && std::chrono::steady_clock::now() - hello_sent < milliseconds(1000)) {
    const auto n = pc->receive(buffer, milliseconds(5));
    for (std::size_t i = 0; i < n; ++i) {
      pfl_decoder_push(&d, buffer[i]);
      pfl_frame got;
      std::uint32_t nonce = 0;
      while (pfl_decoder_next(&d, &got))
        if (pfl_unpack_welcome(&got, &nonce) && nonce == 42) session = got.session;
    }
  }
  ASSERT_NE(session, 0u);
  const auto c = to_wire(robot::Command{robot::Motion::kWalkLong, 0});
  pfl_pack_command(&c, &f);
  f.seq = 1;
  f.session = session;
  pc->send(encode(f, bytes));
  const auto sent = std::chrono::steady_clock::now();
  bool aborted = false;
  auto stopped_after = milliseconds(0);
  while (!aborted && std::chrono::steady_clock::now() - sent < milliseconds(3000)) {
    const auto n = pc->receive(buffer, milliseconds(5));
    for (std::size_t i = 0; i < n; ++i) {
      pfl_decoder_push(&d, buffer[i]);
      pfl_frame got;
      while (pfl_decoder_next(&d, &got)) {
        pfl_status s;
        if (pfl_unpack_status(&got, &s) && s.state == PFL_DONE) {
          aborted = (s.outcome & PFL_OUT_ABORTED) != 0;
          stopped_after =
              std::chrono::duration_cast<milliseconds>(std::chrono::steady_clock::now() - sent);
        }
      }
    }
  }
  stop.store(true);
  serving.join();
  EXPECT_TRUE(aborted);
  EXPECT_TRUE(emulator.stopped_by_watchdog());
  EXPECT_GE(stopped_after.count(), 495);  // the timeout, less the session's 1 ms tick
  EXPECT_LE(stopped_after.count(), 600);  // the timeout, a 5 ms service tick and scheduling
  EXPECT_EQ(emulator.stats().watchdog_stops, 1u);
}

}  // namespace
}  // namespace pfnav::link
