// The body as a Dynamixel device on the firmware's body bus (pfnav robot --body-bus), and the
// Dynamixel Protocol 1.0 codec both sides use (firmware/src/pfnav_dxl.c).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <optional>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "pfnav/link/body_bus.hpp"
#include "pfnav/link/transport.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav_dxl.h"

namespace pfnav::link {
namespace {

std::vector<std::uint8_t> encoded(const dxl_packet& p) {
  std::vector<std::uint8_t> out(DXL_MAX_PACKET);
  out.resize(dxl_encode(&p, out.data(), out.size()));
  return out;
}

dxl_packet packet(std::uint8_t id, std::uint8_t code, std::vector<std::uint8_t> params) {
  dxl_packet p{};
  p.id = id;
  p.code = code;
  p.count = static_cast<std::uint8_t>(params.size());
  std::copy(params.begin(), params.end(), p.params);
  return p;
}

TEST(Dxl, APingIsTheManualsExample) {
  // The AX-12A manual's example: PING to id 1 is FF FF 01 02 01 FB.
  EXPECT_EQ(encoded(packet(1, DXL_PING, {})),
            (std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  // And a READ of the internal temperature (address 43, one byte): FF FF 01 04 02 2B 01 CC.
  EXPECT_EQ(encoded(packet(1, DXL_READ, {0x2B, 0x01})),
            (std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}));
}

TEST(Dxl, TheManualsStatusPacketsDecode) {
  // Answers from the manual: a PING's (no error) and a temperature of 32 °C.
  for (const auto& [bytes, count, first] :
       std::vector<std::tuple<std::vector<std::uint8_t>, std::uint8_t, std::uint8_t>>{
           {{0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC}, 0, 0},
           {{0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB}, 1, 0x20}}) {
    dxl_decoder d;
    dxl_decoder_init(&d);
    int found = 0;
    for (auto b : bytes) {
      dxl_packet p;
      if (dxl_decoder_push(&d, b, &p)) {
        ++found;
        EXPECT_EQ(p.id, 1);
        EXPECT_EQ(p.code, 0);
        EXPECT_EQ(p.count, count);
        if (count > 0) {
          EXPECT_EQ(p.params[0], first);
        }
      }
    }
    EXPECT_EQ(found, 1);
  }
  // And the manual's WRITE example: three bytes from address 0x0C, checksum DC.
  EXPECT_EQ(encoded(packet(1, DXL_WRITE, {0x0C, 0x64, 0xAA})),
            (std::vector<std::uint8_t>{0xFF, 0xFF, 0x01, 0x05, 0x03, 0x0C, 0x64, 0xAA, 0xDC}));
}

TEST(Dxl, TheDecoderFindsPacketsInNoiseAndRejectsBadChecksums) {
  std::mt19937 rng(5);
  dxl_decoder d;
  dxl_decoder_init(&d);
  int found = 0, sent = 0;
  for (int k = 0; k < 2000; ++k) {
    std::vector<std::uint8_t> params(rng() % 40);
    for (auto& b : params) b = static_cast<std::uint8_t>(rng());
    auto bytes = encoded(packet(static_cast<std::uint8_t>(rng() % 200), DXL_WRITE, params));
    const bool corrupt = rng() % 4 == 0;
    if (corrupt)
      bytes[2 + rng() % (bytes.size() - 2)] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    sent += corrupt ? 0 : 1;
    for (int noise = static_cast<int>(rng() % 4); noise > 0; --noise)
      bytes.insert(bytes.begin(), static_cast<std::uint8_t>(rng() % 0xFE));
    for (auto b : bytes) {
      dxl_packet p;
      if (dxl_decoder_push(&d, b, &p)) {
        ++found;
        EXPECT_EQ(p.code, DXL_WRITE);
      }
    }
  }
  // A corrupted packet may hide a later good one for a while, never lose it for good: all the
  // good ones but a few whose bytes a corrupted length swallowed.
  EXPECT_GE(found, sent - 20);
  EXPECT_LE(found, sent + 5);  // a corrupted one passes the 8-bit checksum about 1 in 256
  EXPECT_GT(d.stats.checksum_errors, 300u);
}

// The body server on a thread, and the firmware's side of the bus in the test.
struct Bus {
  supervisor::SimulationSetup setup = supervisor::load_setup(supervisor::RunOptions{});
  robot::Body body{setup.body, setup.world, 3};
  std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> ends = make_inproc_pair();
  std::ostringstream log;
  BodyBusServer server{*ends.second, body, 1000, &log};
  std::atomic<bool> stop{false};
  std::thread serving{[this] { server.serve(stop); }};
  dxl_decoder decoder{};

  Bus() { dxl_decoder_init(&decoder); }
  ~Bus() { finish(); }
  void finish() {
    stop.store(true);
    if (serving.joinable()) serving.join();
  }
  void send(const std::vector<std::uint8_t>& bytes) { ends.first->send(bytes); }
  std::optional<dxl_packet> answer(
      std::chrono::milliseconds wait = std::chrono::milliseconds(300)) {
    std::array<std::uint8_t, 256> buffer;
    const auto until = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < until) {
      const auto n = ends.first->receive(buffer, std::chrono::milliseconds(5));
      for (std::size_t i = 0; i < n; ++i) {
        dxl_packet p;
        if (dxl_decoder_push(&decoder, buffer[i], &p)) return p;
      }
    }
    return std::nullopt;
  }
  std::optional<dxl_packet> transact(const dxl_packet& p) {
    send(encoded(p));
    return answer();
  }
  std::vector<std::uint8_t> read(std::uint8_t address, std::uint8_t count) {
    const auto a = transact(packet(BODY_ID, DXL_READ, {address, count}));
    if (!a || a->code != 0) return {};
    return {a->params, a->params + a->count};
  }
};

TEST(BodyBus, TheDeviceSaysWhatItIsAndHowFastItRuns) {
  Bus bus;
  const auto ping = bus.transact(packet(BODY_ID, DXL_PING, {}));
  ASSERT_TRUE(ping);
  EXPECT_EQ(ping->code, 0);
  const auto head = bus.read(BODY_MODEL_NUMBER, 6);
  ASSERT_EQ(head.size(), 6u);
  EXPECT_EQ(dxl_get16(&head[0]), BODY_MODEL);
  EXPECT_EQ(head[BODY_FIRMWARE], BODY_VERSION);
  EXPECT_EQ(dxl_get16(&head[BODY_SPEED]), 1000);
}

TEST(BodyBus, AMotionRunsForItsDurationThenReportsItsOutcome) {
  Bus bus;
  std::vector<std::uint8_t> go{BODY_MOTION, 2 /* walk long */, 0, 0, BODY_GO};
  const auto ack = bus.transact(packet(BODY_ID, DXL_WRITE, go));
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->code, 0);
  auto state = bus.read(BODY_STATE, BODY_STATUS_SIZE);
  ASSERT_EQ(state.size(), BODY_STATUS_SIZE);
  EXPECT_EQ(state[0], PFL_RUNNING);  // a long walk takes seconds: milliseconds at 1000x
  EXPECT_EQ(state[BODY_STARTS - BODY_STATE], 1);
  const std::uint32_t duration_ms = dxl_get32(&state[BODY_DURATION - BODY_STATE]);
  EXPECT_GT(duration_ms, 1000u);
  std::this_thread::sleep_for(std::chrono::milliseconds(duration_ms / 1000 + 20));
  state = bus.read(BODY_STATE, BODY_STATUS_SIZE);
  EXPECT_EQ(state[0], PFL_DONE);
  EXPECT_GT(dxl_get16(&state[BODY_MOVED - BODY_STATE]), 100);  // mm of a 30 cm walk
  // The sensors now: the body's time has moved on by the walk.
  const auto sensors = bus.read(BODY_SENSORS, BODY_SENSORS_SIZE);
  ASSERT_EQ(sensors.size(), BODY_SENSORS_SIZE);
  pfl_sensor m;
  ASSERT_TRUE(body_unpack_sensors(sensors.data(), &m));
  EXPECT_EQ(m.time_ms, duration_ms);
  EXPECT_GT(m.ir_adc[0], 0);
}

TEST(BodyBus, StopsAbortTheMotionAndANewSessionPutsTheBodyBack) {
  Bus bus;
  ASSERT_TRUE(bus.transact(packet(BODY_ID, DXL_WRITE, {BODY_MOTION, 2, 0, 0, BODY_GO})));
  ASSERT_TRUE(bus.transact(packet(BODY_ID, DXL_WRITE, {BODY_CONTROL, BODY_STOP_WATCHDOG})));
  auto state = bus.read(BODY_STATE, BODY_STATUS_SIZE);
  EXPECT_EQ(state[0], PFL_DONE);
  EXPECT_TRUE(state[BODY_OUTCOME - BODY_STATE] & PFL_OUT_ABORTED);
  pfl_sensor m;
  ASSERT_TRUE(body_unpack_sensors(bus.read(BODY_SENSORS, BODY_SENSORS_SIZE).data(), &m));
  EXPECT_GT(m.time_ms, 0u);
  ASSERT_TRUE(bus.transact(packet(BODY_ID, DXL_WRITE, {BODY_CONTROL, BODY_STOP_SESSION})));
  ASSERT_TRUE(body_unpack_sensors(bus.read(BODY_SENSORS, BODY_SENSORS_SIZE).data(), &m));
  EXPECT_EQ(m.time_ms, 0u);  // back at the start
  bus.finish();
  EXPECT_EQ(bus.server.stats().watchdog_stops, 1u);
  EXPECT_EQ(bus.server.stats().sessions, 1u);
  EXPECT_NE(bus.log.str().find("watchdog stopped the body mid-motion"), std::string::npos);
  EXPECT_NE(bus.log.str().find("a new session"), std::string::npos);
}

TEST(BodyBus, BadRequestsGetAnErrorAndChangeNothing) {
  Bus bus;
  // Read-only bytes, beyond the table, an unknown control code, a motion that does not exist.
  for (const auto& params : std::vector<std::vector<std::uint8_t>>{{BODY_SPEED, 9, 9},
                                                                   {BODY_STATE, PFL_DONE},
                                                                   {BODY_TABLE_SIZE - 1, 1, 2},
                                                                   {BODY_CONTROL, 99}}) {
    const auto a = bus.transact(packet(BODY_ID, DXL_WRITE, params));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->code, DXL_ERR_RANGE);
  }
  auto a = bus.transact(packet(BODY_ID, DXL_READ, {BODY_TABLE_SIZE - 2, 8}));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->code, DXL_ERR_RANGE);
  a = bus.transact(packet(BODY_ID, DXL_READ, {0, DXL_MAX_PARAMS + 1}));  // more than a packet holds
  ASSERT_TRUE(a);
  EXPECT_EQ(a->code, DXL_ERR_RANGE);
  // A control code that does not exist, written with a motion: neither is taken.
  a = bus.transact(packet(BODY_ID, DXL_WRITE, {BODY_MOTION, 3, 0, 0, 77}));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->code, DXL_ERR_RANGE);
  EXPECT_EQ(bus.read(BODY_MOTION, 1), std::vector<std::uint8_t>{0});
  a = bus.transact(packet(BODY_ID, 0x55, {}));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->code, DXL_ERR_INSTRUCTION);
  EXPECT_EQ(dxl_get16(&bus.read(BODY_SPEED, 2)[0]), 1000);
  // Another device's packet and a corrupted one: no answer at all.
  EXPECT_FALSE(bus.transact(packet(7, DXL_PING, {})));
  auto bytes = encoded(packet(BODY_ID, DXL_PING, {}));
  bytes.back() ^= 0x01;
  bus.send(bytes);
  EXPECT_FALSE(bus.answer(std::chrono::milliseconds(100)));
  // A motion number outside the table: the motion is refused, not run.
  ASSERT_TRUE(bus.transact(packet(BODY_ID, DXL_WRITE, {BODY_MOTION, 42, 0, 0, BODY_GO})));
  const auto state = bus.read(BODY_STATE, BODY_STATUS_SIZE);
  EXPECT_TRUE(state[BODY_OUTCOME - BODY_STATE] & PFL_OUT_REFUSED);
  bus.finish();
  EXPECT_EQ(bus.server.stats().checksum_errors, 1u);
  EXPECT_EQ(bus.server.stats().other_ids, 1u);
}

TEST(BodyBus, RandomPacketsAndNoiseGetWellFormedAnswersOrNone) {
  Bus bus;
  std::mt19937 rng(11);
  int answers = 0;
  for (int k = 0; k < 400; ++k) {
    std::vector<std::uint8_t> params(rng() % 12);
    for (auto& b : params) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : rng() % 0x90);
    const std::uint8_t codes[] = {DXL_PING, DXL_READ, DXL_WRITE, 0x04, 0x83};
    auto bytes = encoded(packet(rng() % 8 == 0 ? static_cast<std::uint8_t>(rng() % 250) : BODY_ID,
                                codes[rng() % 5], params));
    if (rng() % 6 == 0) bytes[rng() % bytes.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    if (rng() % 6 == 0) bytes.resize(rng() % bytes.size());  // cut
    for (int noise = static_cast<int>(rng() % 3); noise > 0; --noise)
      bytes.push_back(static_cast<std::uint8_t>(rng() % 0xFE));
    bus.send(bytes);
    while (const auto a = bus.answer(std::chrono::milliseconds(5))) {
      ++answers;
      EXPECT_EQ(a->id, BODY_ID);
      EXPECT_TRUE(a->code == 0 || a->code == DXL_ERR_RANGE || a->code == DXL_ERR_INSTRUCTION);
    }
  }
  while (const auto a = bus.answer(std::chrono::milliseconds(200))) ++answers;  // late ones
  EXPECT_GT(answers, 100);
  // Still itself: the table's constants are where they were, and it answers.
  const auto head = bus.read(BODY_MODEL_NUMBER, 6);
  ASSERT_EQ(head.size(), 6u);
  EXPECT_EQ(dxl_get16(&head[0]), BODY_MODEL);
  EXPECT_EQ(dxl_get16(&head[BODY_SPEED]), 1000);
}

TEST(BodyBus, TheFirmwaresReportIsKept) {
  Bus bus;
  std::vector<std::uint8_t> w{BODY_FIRMWARE_STATS};
  for (std::uint32_t i = 0; i < BODY_FW_COUNT; ++i) {
    w.resize(w.size() + 4);
    dxl_put32(&w[w.size() - 4], 100 + i);
  }
  ASSERT_TRUE(bus.transact(packet(BODY_ID, DXL_WRITE, w)));
  bus.finish();
  ASSERT_TRUE(bus.server.stats().firmware_reported);
  EXPECT_EQ(bus.server.stats().firmware[BODY_FW_CRC_ERRORS], 101u);
  EXPECT_EQ(bus.server.stats().firmware[BODY_FW_RX_OVERRUNS], 100u + BODY_FW_RX_OVERRUNS);
}

}  // namespace
}  // namespace pfnav::link
