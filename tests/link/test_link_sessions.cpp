// The link against restarts, replays and spoofing, over real UDP and a serial pseudo-terminal
// (docs/protocol.md, "Sessions"): a restarted PC is obeyed and finds the robot at its start, a
// capture of an earlier mission replayed at the robot executes nothing, and a second sender
// neither steers the robot nor reaches the PC.

#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>
#include <algorithm>

#include <atomic>
#include <mutex>
#include <thread>

#include "link_test_util.hpp"
#include "pfnav/link/emulator.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/link/wire.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace pfnav::link {
namespace {

using std::chrono::milliseconds;

constexpr double kSpeed = 25;

// Keeps a copy of every chunk one side sends: the attacker's capture.
class Recording final : public Transport {
 public:
  explicit Recording(Transport& inner) : inner_(inner) {}
  void send(std::span<const std::uint8_t> bytes) override {
    {
      std::lock_guard lock(mutex_);
      sent_.emplace_back(bytes.begin(), bytes.end());
    }
    inner_.send(bytes);
  }
  std::size_t receive(std::span<std::uint8_t> buffer, milliseconds timeout) override {
    return inner_.receive(buffer, timeout);
  }
  std::string describe() const override { return inner_.describe(); }
  std::vector<std::vector<std::uint8_t>> sent() const {
    std::lock_guard lock(mutex_);
    return sent_;
  }

 private:
  Transport& inner_;
  mutable std::mutex mutex_;
  std::vector<std::vector<std::uint8_t>> sent_;
};

// The emulator on a thread, serving `robot_end` with config1's robot until destroyed.
struct Emulator {
  supervisor::SimulationSetup setup = supervisor::load_setup(supervisor::RunOptions{});
  robot::Body body{setup.body, setup.world, 7};
  RobotEmulator emulator;
  std::atomic<bool> stop{false};
  std::thread serving;
  Emulator(Transport& robot_end, std::optional<LinkKey> key = std::nullopt)
      : emulator(robot_end, body, options(key)) {
    serving = std::thread([this] { emulator.serve(stop); });
  }
  ~Emulator() {
    stop.store(true);
    serving.join();
  }
  static EmulatorOptions options(std::optional<LinkKey> key) {
    EmulatorOptions o;
    o.speed = kSpeed;
    o.key = key;
    return o;
  }
};

supervisor::RunResult mission(supervisor::RobotPort& robot) {
  supervisor::RunOptions o;
  o.seed = 7;
  o.robot = &robot;
  return supervisor::run_mission(o);
}

// A PC runs a few commands and then dies without a word (kill -9, a pulled cable).
void pc_that_dies(Transport& pc, int commands, std::optional<LinkKey> key = std::nullopt) {
  auto options = LinkOptions{}.scaled(kSpeed);
  options.key = key;
  LinkedRobot linked(pc, options);
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  for (int i = 0; i < commands; ++i)
    linked.execute(
        robot::Command{i % 2 ? robot::Motion::kTurnLeft : robot::Motion::kWalkShort, 30});
}

// The case: a second PC after the first was interrupted is obeyed, and finds the robot
// (and its target) as at the start — a second whole mission succeeds.
void a_restarted_pc_completes_a_mission(Transport& robot_end,
                                        const std::function<std::unique_ptr<Transport>()>& pc) {
  Emulator robot(robot_end);
  {
    auto first = pc();
    pc_that_dies(*first, 12);
  }
  for (int run = 0; run < 2; ++run) {  // and again after a whole mission
    auto next = pc();
    // Given up only after 3 s of wall time: 8 s of robot time at 25× is 0.32 s, which a loaded
    // CI machine's scheduler alone once exceeded (given_up 1, the mission a success).
    auto options = LinkOptions{}.scaled(kSpeed);
    options.give_up = std::max(options.give_up, std::chrono::milliseconds(3000));
    LinkedRobot linked(*next, options);
    ASSERT_TRUE(linked.connect(milliseconds(2000))) << run;
    const auto r = mission(linked);
    EXPECT_TRUE(r.success) << r.outcome;
    EXPECT_EQ(linked.stats().given_up, 0u);
  }
  const auto s = robot.emulator.stats();
  EXPECT_EQ(s.sessions, 3u);
}

TEST(LinkSessions, ARestartedPcIsObeyedOverUdp) {
  auto [robot_end, port] = test::bind_udp_robot();
  const auto uri = "udp://127.0.0.1:" + std::to_string(port);
  a_restarted_pc_completes_a_mission(*robot_end, [&] { return open_transport(uri, Role::kPc); });
}

TEST(LinkSessions, ARestartedPcIsObeyedOverASerialLine) {
  test::Pty pty;
  auto robot_end = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  a_restarted_pc_completes_a_mission(
      *robot_end, [&] { return std::make_unique<test::FdTransport>(pty.master); });
}

// A robot that lost the PC's session (another PC took it) while its frames still arrive: the PC
// stops with a clear error instead of waiting forever.
TEST(LinkSessions, APcWhoseCommandsAreNotAcknowledgedGivesUpWithAClearError) {
  auto [a, b] = make_inproc_pair();
  // A robot that welcomes the PC into session 0x5eed, then streams frames of another session
  // and never answers a command.
  std::atomic<bool> stop{false};
  const std::uint32_t session = 0x5eed;
  std::thread mute([&, end = b.get()] {
    pfl_decoder d;
    pfl_decoder_init(&d);
    std::array<std::uint8_t, 256> buffer;
    std::uint8_t seq = 0;
    while (!stop.load()) {
      const auto n = end->receive(buffer, milliseconds(2));
      for (std::size_t i = 0; i < n; ++i) {
        pfl_decoder_push(&d, buffer[i]);
        pfl_frame f;
        std::uint32_t nonce = 0;
        while (pfl_decoder_next(&d, &f))
          if (pfl_unpack_hello(&f, &nonce)) {
            pfl_frame w{};
            pfl_pack_welcome(nonce, &w);
            w.session = session;
            FrameBytes bytes;
            end->send(encode(w, bytes));
          }
      }
      pfl_sensor s{};
      pfl_frame f{};
      pfl_pack_sensor(&s, &f);
      f.session = session + 1;
      f.seq = seq++;
      FrameBytes bytes;
      end->send(encode(f, bytes));
    }
  });
  LinkedRobot linked(*a, LinkOptions{}.scaled(kSpeed));
  EXPECT_FALSE(linked.connect(milliseconds(100)));  // welcomed, but no frame of the session
  EXPECT_EQ(linked.session(), session);
  try {
    linked.execute(robot::Command{robot::Motion::kWalkShort, 0});
    ADD_FAILURE() << "no error";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("not acknowledged command 1"), std::string::npos)
        << e.what();
  }
  stop.store(true);
  mute.join();
}

// Another UDP socket on the same machine: the attacker.
struct Sender {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ~Sender() { ::close(fd); }
  void send_to(const std::string& host_port, const std::vector<std::uint8_t>& bytes) const {
    const auto colon = host_port.rfind(':');
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(std::stoi(host_port.substr(colon + 1))));
    ::inet_pton(AF_INET, host_port.substr(0, colon).c_str(), &to.sin_addr);
    (void)::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                   sizeof to);
  }
};

TEST(LinkSessions, ACaptureOfAnEarlierMissionReplayedOverUdpExecutesNothing) {
  auto [robot_end, port] = test::bind_udp_robot();
  const auto uri = "udp://127.0.0.1:" + std::to_string(port);
  Emulator robot(*robot_end);
  std::vector<std::vector<std::uint8_t>> capture;
  {
    auto first = open_transport(uri, Role::kPc);
    Recording recording(*first);
    pc_that_dies(recording, 30);
    capture = recording.sent();
  }
  ASSERT_GT(capture.size(), 30u);
  const auto before = robot.emulator.stats().commands;
  auto pc = open_transport(uri, Role::kPc);
  LinkedRobot linked(*pc, LinkOptions{}.scaled(kSpeed));
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  // The attacker replays the whole capture, over and over, while the new mission runs.
  std::atomic<bool> stop{false};
  std::thread attacker([&] {
    Sender s;
    for (std::size_t i = 0; !stop.load(); ++i) {
      s.send_to("127.0.0.1:" + std::to_string(port), capture[i % capture.size()]);
      std::this_thread::sleep_for(milliseconds(1));
    }
  });
  const auto r = mission(linked);
  stop.store(true);
  attacker.join();
  EXPECT_TRUE(r.success) << r.outcome;
  const auto s = robot.emulator.stats();
  EXPECT_EQ(s.commands - before, linked.stats().commands);  // the PC's commands, nothing more
  EXPECT_GT(s.foreign_sources, 100u);
  EXPECT_EQ(s.sessions, 2u);  // the replayed HELLO did not take the robot from the live PC
}

TEST(LinkSessions, ACaptureReplayedIntoTheSerialLineExecutesNothing) {
  test::Pty pty;
  auto robot_end = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  Emulator robot(*robot_end);
  std::vector<std::vector<std::uint8_t>> capture;
  {
    test::FdTransport first(pty.master);
    Recording recording(first);
    pc_that_dies(recording, 30);
    capture = recording.sent();
  }
  const auto before = robot.emulator.stats().commands;
  test::FdTransport pc(pty.master);
  LinkedRobot linked(pc, LinkOptions{}.scaled(kSpeed));
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  // The old frames in the same byte stream (a second radio on the channel): the session id
  // tells them apart.
  std::atomic<bool> stop{false};
  std::thread attacker([&] {
    test::FdTransport line(pty.master);
    for (std::size_t i = 0; !stop.load(); ++i) {
      line.send(capture[i % capture.size()]);
      std::this_thread::sleep_for(milliseconds(3));
    }
  });
  const auto r = mission(linked);
  stop.store(true);
  attacker.join();
  EXPECT_TRUE(r.success) << r.outcome;
  const auto s = robot.emulator.stats();
  EXPECT_EQ(s.commands - before, linked.stats().commands);
  EXPECT_GT(s.foreign, 100u);
}

TEST(LinkSessions, ASecondUdpSenderNeitherSteersTheRobotNorReachesThePc) {
  auto [robot_end, port] = test::bind_udp_robot();
  const auto uri = "udp://127.0.0.1:" + std::to_string(port);
  Emulator robot(*robot_end);
  auto pc = open_transport(uri, Role::kPc);
  LinkedRobot linked(*pc, LinkOptions{}.scaled(kSpeed));
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  const auto pc_address = robot_end->peer();
  ASSERT_FALSE(pc_address.empty());
  std::atomic<bool> stop{false};
  std::thread spoofer([&] {
    Sender s;
    std::uint8_t seq = 0;
    while (!stop.load()) {
      // To the robot: commands of the live session, numbered just ahead of the PC's.
      pfl_frame f{};
      const pfl_command turn{5, 18000};
      pfl_pack_command(&turn, &f);
      f.session = linked.session();
      f.seq = static_cast<std::uint8_t>(linked.stats().commands + 1 + seq++ % 4);
      FrameBytes bytes;
      const auto wire = encode(f, bytes);
      s.send_to("127.0.0.1:" + std::to_string(port), {wire.begin(), wire.end()});
      // To the PC: a status "fell" for its command and a sensor frame saying it lies down.
      pfl_status st{
          static_cast<std::uint8_t>(linked.stats().commands), PFL_DONE, 1, 0, 0, PFL_OUT_FELL};
      pfl_pack_status(&st, &f);
      f.session = linked.session();
      const auto status = encode(f, bytes);
      s.send_to(pc_address, {status.begin(), status.end()});
      std::this_thread::sleep_for(milliseconds(1));
    }
  });
  const auto r = mission(linked);
  stop.store(true);
  spoofer.join();
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_EQ(r.falls, 0);
  const auto s = robot.emulator.stats();
  EXPECT_EQ(s.commands, linked.stats().commands);
  EXPECT_GT(s.foreign_sources, 100u);
}

// On a serial line (one radio channel) a second sender cannot be told apart by its address:
// with a key, its forged frames of the live session are refused by their tags.
TEST(LinkSessions, ASecondSenderOnTheSerialLineIsRefusedByTheKey) {
  const LinkKey key{7, 7, 7, 7, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  test::Pty pty;
  auto robot_end = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  Emulator robot(*robot_end, key);
  test::FdTransport pc(pty.master);
  auto options = LinkOptions{}.scaled(kSpeed);
  options.key = key;
  LinkedRobot linked(pc, options);
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  std::atomic<bool> stop{false};
  std::thread spoofer([&] {
    test::FdTransport line(pty.master);
    std::uint8_t k = 0;
    while (!stop.load()) {
      // Turn around, numbered just ahead of the PC, in the live session, tagged with no key or
      // another one.
      pfl_frame f{};
      const pfl_command turn{5, 18000};
      pfl_pack_command(&turn, &f);
      f.session = linked.session();
      f.seq = static_cast<std::uint8_t>(linked.stats().commands + 1 + k % 4);
      LinkKey other = key;
      other[0] = static_cast<std::uint8_t>(other[0] ^ (k | 1));
      FrameBytes bytes;
      line.send(encode(f, bytes, k % 2 ? &other : nullptr));
      ++k;
      std::this_thread::sleep_for(milliseconds(3));
    }
  });
  const auto r = mission(linked);
  stop.store(true);
  spoofer.join();
  EXPECT_TRUE(r.success) << r.outcome;
  const auto s = robot.emulator.stats();
  EXPECT_EQ(s.commands, linked.stats().commands);
  EXPECT_GT(s.unauthenticated, 100u);
}

TEST(LinkSessions, TheAuthenticatedModeRunsAMissionAndRefusesAnotherKey) {
  const LinkKey key{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  LinkKey wrong = key;
  wrong[0] ^= 0x80;
  auto [a, b] = make_inproc_pair();
  Emulator robot(*b, key);
  {
    auto options = LinkOptions{}.scaled(kSpeed);
    options.key = wrong;
    LinkedRobot intruder(*a, options);
    EXPECT_FALSE(intruder.connect(milliseconds(300)));
  }
  EXPECT_GT(robot.emulator.stats().unauthenticated, 0u);
  EXPECT_EQ(robot.emulator.stats().sessions, 0u);
  auto options = LinkOptions{}.scaled(kSpeed);
  options.key = key;
  LinkedRobot linked(*a, options);
  ASSERT_TRUE(linked.connect(milliseconds(2000)));
  const auto r = mission(linked);
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_EQ(linked.stats().unauthenticated, 0u);
}

}  // namespace
}  // namespace pfnav::link
