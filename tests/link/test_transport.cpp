// Transports: URIs (and their errors), loopback UDP, a serial line over a pseudo-terminal
// pair, the in-process pair, and fault injection doing what its profile says.

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <numeric>
#include <thread>

#include "link_test_util.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/link_faults.hpp"
#include "pfnav/link/transport.hpp"

namespace pfnav::link {
namespace {

using std::chrono::milliseconds;

TEST(Uri, ParsesTheThreeSchemesAndNamesWhatIsWrong) {
  const auto u = parse_uri("udp://127.0.0.1:9000");
  EXPECT_EQ(u.scheme, "udp");
  EXPECT_EQ(u.host, "127.0.0.1");
  EXPECT_EQ(u.port, 9000);
  const auto s = parse_uri("serial:///dev/ttyUSB0?baud=115200");
  EXPECT_EQ(s.path, "/dev/ttyUSB0");
  EXPECT_EQ(s.baud, 115200);
  EXPECT_EQ(parse_uri("serial:///dev/ttyUSB0").baud, 57600);
  EXPECT_EQ(parse_uri("inproc").scheme, "inproc");
  for (const char* bad : {"udp://host", "udp://h:0", "udp://h:99999", "tcp://h:1", "serial://x",
                          "serial:///dev/x?speed=1", "serial:///dev/x?baud=12", "nothing"}) {
    try {
      parse_uri(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  try {
    open_transport("serial:///dev/no-such-tty", Role::kPc);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open /dev/no-such-tty: No such file"),
              std::string::npos)
        << e.what();
  }
}

std::vector<std::uint8_t> receive_all(Transport& t, std::size_t want, milliseconds timeout) {
  std::vector<std::uint8_t> got;
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::array<std::uint8_t, 256> buffer;
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    const auto n = t.receive(buffer, milliseconds(10));
    got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return got;
}

TEST(Udp, TheRobotAnswersOnlyThePeerItWasPinnedTo) {
  const auto [robot, port] = test::bind_udp_robot();
  auto pc = open_transport("udp://127.0.0.1:" + std::to_string(port), Role::kPc);
  const std::vector<std::uint8_t> hello{1, 2, 3};
  pc->send(hello);
  EXPECT_EQ(receive_all(*robot, 3, milliseconds(1000)), hello);
  EXPECT_TRUE(robot->from_peer());  // nobody pinned yet: everyone is
  const std::vector<std::uint8_t> reply{9, 8};
  robot->send(reply);  // not pinned: to nobody
  std::array<std::uint8_t, 8> none;
  EXPECT_EQ(pc->receive(none, milliseconds(50)), 0u);
  robot->pin_peer();
  EXPECT_NE(robot->peer().find("127.0.0.1:"), std::string::npos);
  robot->send(reply);
  EXPECT_EQ(receive_all(*pc, 2, milliseconds(1000)), reply);
  // A second sender is heard but flagged, and the replies still go to the pinned PC.
  auto other = open_transport("udp://127.0.0.1:" + std::to_string(port), Role::kPc);
  other->send(hello);
  EXPECT_EQ(receive_all(*robot, 3, milliseconds(1000)), hello);
  EXPECT_FALSE(robot->from_peer());
  robot->send(reply);
  EXPECT_EQ(receive_all(*pc, 2, milliseconds(1000)), reply);
  EXPECT_EQ(other->receive(none, milliseconds(50)), 0u);
}

TEST(Serial, BytesCrossAPseudoTerminalAt57600Baud) {
  test::Pty pty;
  auto robot = open_transport("serial://" + pty.slave_path + "?baud=57600", Role::kRobot);
  test::FdTransport pc(pty.master);
  std::vector<std::uint8_t> data(300);
  std::iota(data.begin(), data.end(), 0);
  pc.send(data);
  EXPECT_EQ(receive_all(*robot, data.size(), milliseconds(2000)), data);
  robot->send(data);
  EXPECT_EQ(receive_all(pc, data.size(), milliseconds(2000)), data);
}

TEST(Inproc, APairCarriesBytesBothWays) {
  auto [a, b] = make_inproc_pair();
  const std::vector<std::uint8_t> x{5, 6, 7};
  a->send(x);
  EXPECT_EQ(receive_all(*b, 3, milliseconds(100)), x);
  b->send(x);
  EXPECT_EQ(receive_all(*a, 3, milliseconds(100)), x);
  std::array<std::uint8_t, 4> none;
  EXPECT_EQ(a->receive(none, milliseconds(5)), 0u);
}

// Sends `frames` 10-byte frames through a faulty end and counts what the other end receives.
struct FaultRun {
  FaultStats stats;
  std::size_t frames_received = 0, bytes_received = 0;
};

FaultRun run_faults(const std::string& yaml, int frames) {
  auto [a, b] = make_inproc_pair();
  FaultyTransport faulty(std::move(a), parse_link_faults(yaml, "test.yaml"), 7);
  std::vector<std::uint8_t> frame(10, 0);
  FaultRun r;
  std::array<std::uint8_t, 4096> buffer;
  for (int i = 0; i < frames; ++i) {
    faulty.send(frame);
    for (std::size_t n; (n = b->receive(buffer, milliseconds(0))) > 0;) r.bytes_received += n;
  }
  faulty.receive(buffer, milliseconds(60));  // lets delayed frames out
  for (std::size_t n; (n = b->receive(buffer, milliseconds(0))) > 0;) r.bytes_received += n;
  r.stats = faulty.stats();
  r.frames_received = r.bytes_received / 10;
  return r;
}

TEST(LinkFaults, GilbertElliottLossIsBurstyAtTheProfilesMeanRate) {
  const std::string yaml = "loss: { good: 0.08, bad: 0.8, enter_bad: 0.05, leave_bad: 0.25 }\n";
  EXPECT_NEAR(parse_link_faults(yaml, "t").mean_loss(), 0.20, 0.001);
  const auto r = run_faults(yaml, 20000);
  EXPECT_NEAR(static_cast<double>(r.stats.lost) / 20000, 0.20, 0.02);
  EXPECT_EQ(r.frames_received, 20000 - r.stats.lost);
}

TEST(LinkFaults, EveryKindDoesWhatItSays) {
  EXPECT_GT(run_faults("bit_error_rate: 0.001\n", 5000).stats.corrupted, 200u);
  const auto dup = run_faults("duplicate: 0.1\n", 5000);
  EXPECT_NEAR(static_cast<double>(dup.stats.duplicated), 500, 100);
  EXPECT_EQ(dup.frames_received, 5000 + dup.stats.duplicated);
  const auto drop = run_faults("byte_drop: 0.01\n", 5000);
  EXPECT_NEAR(static_cast<double>(drop.stats.bytes_dropped), 500, 100);
  EXPECT_EQ(drop.bytes_received, 50000 - drop.stats.bytes_dropped);
  EXPECT_GT(run_faults("reorder: 0.1\n", 2000).stats.reordered, 100u);
  // Delay: nothing arrives at once, everything after the delay.
  auto [a, b] = make_inproc_pair();
  FaultyTransport late(std::move(a), parse_link_faults("delay_ms: 30\n", "t"), 1);
  late.send(std::vector<std::uint8_t>{1});
  std::array<std::uint8_t, 8> buffer;
  EXPECT_EQ(b->receive(buffer, milliseconds(5)), 0u);
  late.receive(buffer, milliseconds(40));
  EXPECT_EQ(b->receive(buffer, milliseconds(5)), 1u);
}

TEST(LinkFaults, AnOutageLosesEverythingForItsDuration) {
  auto [a, b] = make_inproc_pair();
  // Outages every 10 ms on average, 50 ms each, at speed 1: most of the time is outage.
  FaultyTransport faulty(
      std::move(a), parse_link_faults("outage: { every_s: 0.01, duration_s: 0.05 }\n", "t"), 3);
  for (int i = 0; i < 100; ++i) {
    faulty.send(std::vector<std::uint8_t>{1});
    std::this_thread::sleep_for(milliseconds(1));
  }
  EXPECT_GT(faulty.stats().outages, 0u);
  EXPECT_GT(faulty.stats().outage_losses, 50u);
}

TEST(LinkFaults, BadProfilesNameTheLineAndKey) {
  const auto message = [](const std::string& yaml) {
    try {
      parse_link_faults(yaml, "faults.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("loss: { good: 2 }\n").find("faults.yaml:1:15: error"), std::string::npos)
      << message("loss: { good: 2 }\n");
  EXPECT_NE(message("name: x\nloss_rate: 0.1\n").find("faults.yaml:2:1: error"), std::string::npos);
  EXPECT_NE(message("delay_ms: soon\n").find("'delay_ms' is a number"), std::string::npos);
  EXPECT_NE(message("[1, 2").find("faults.yaml:"), std::string::npos);
  EXPECT_THROW(read_link_faults("no-such-profile"), InputError);
  EXPECT_TRUE(read_link_faults("flaky").any());
  EXPECT_NEAR(read_link_faults("flaky").mean_loss(), 0.20, 0.005);
  EXPECT_FALSE(read_link_faults("none").any());
}

}  // namespace
}  // namespace pfnav::link

namespace pfnav::link {
namespace {

// Found by the fuzzer: a name that is a mapping, a key that is a sequence — yaml-cpp's own
// exceptions escaped as internal errors.
TEST(LinkFaults, KeysAndNamesThatAreNotTextAreLocatedErrors) {
  for (const auto& [text, where] : {std::pair{"name: { per_step: 1.01 }\n", "f.yaml:1:7: error"},
                                    std::pair{"name: x\n[a]: 1\n", "f.yaml:2:1: error"}}) {
    try {
      (void)parse_link_faults(text, "f.yaml");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace pfnav::link
