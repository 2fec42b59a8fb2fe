// The link protocol from the C++ side: pfnav's types on the wire against the shared test
// vectors, the decoder on cut and corrupted streams, and a property test over a million
// corrupted command frames: none may make the robot execute a command that was not sent.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sodium.h>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {
namespace {

std::vector<std::uint8_t> hex(const std::string& h) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2)
    out.push_back(static_cast<std::uint8_t>(std::stoi(h.substr(i, 2), nullptr, 16)));
  return out;
}

struct Vector {
  std::string kind;
  std::map<std::string, std::string> fields;
  std::vector<std::uint8_t> bytes;
  long num(const std::string& k) const { return std::stol(fields.at(k)); }
};

std::vector<Vector> read_vectors() {
  std::ifstream in(std::string(PFNAV_SOURCE_DIR) + "/firmware/test-vectors.txt");
  std::vector<Vector> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    Vector v;
    std::istringstream words(line);
    words >> v.kind;
    for (std::string w; words >> w;) {
      if (w == "=") {
        words >> w;
        v.bytes = hex(w);
        break;
      }
      const auto eq = w.find('=');
      v.fields[w.substr(0, eq)] = w.substr(eq + 1);
    }
    out.push_back(v);
  }
  return out;
}

constexpr LinkKey kVectorKey{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};

std::vector<std::uint8_t> frame_bytes(pfl_frame f, long seq, long ack, std::uint32_t session = 0,
                                      const LinkKey* key = nullptr) {
  f.seq = static_cast<std::uint8_t>(seq);
  f.ack = static_cast<std::uint8_t>(ack);
  f.session = session;
  FrameBytes out;
  const auto s = encode(f, out, key);
  return {s.begin(), s.end()};
}

std::vector<std::uint8_t> vector_bytes(const pfl_frame& f, const Vector& v) {
  return frame_bytes(f, v.num("seq"), v.num("ack"), static_cast<std::uint32_t>(v.num("session")),
                     v.fields.count("key") ? &kVectorKey : nullptr);
}

TEST(WireFormat, PfnavTypesEncodeToTheSharedTestVectors) {
  const auto vectors = read_vectors();
  int checked = 0;
  for (const auto& v : vectors) {
    SCOPED_TRACE(v.kind);
    if (v.kind == "command") {
      const robot::Command c{static_cast<robot::Motion>(v.num("motion")),
                             static_cast<double>(v.num("angle_cdeg")) / 100};
      pfl_frame f{};
      const auto w = to_wire(c);
      pfl_pack_command(&w, &f);
      EXPECT_EQ(vector_bytes(f, v), v.bytes);
      const auto back = from_wire(w);
      ASSERT_TRUE(back);
      EXPECT_EQ(back->motion, c.motion);
      EXPECT_DOUBLE_EQ(back->angle_deg, c.angle_deg);
      ++checked;
    } else if (v.kind == "sensor") {
      robot::SensorFrame s;
      s.time_s = static_cast<double>(v.num("time_ms")) / 1000;
      std::istringstream ir(v.fields.at("ir"));
      for (auto& a : s.ir_adc) {
        std::string n;
        std::getline(ir, n, ',');
        a = static_cast<std::uint16_t>(std::stoi(n));
      }
      s.pan_deg = static_cast<double>(v.num("pan_cdeg")) / 100;
      s.fallen = (v.num("flags") & PFL_FLAG_FALLEN) != 0;
      const bool battery = (v.num("flags") & PFL_FLAG_BATTERY_LOW) != 0;
      if (v.fields.at("regions") != "-") {
        std::istringstream rs(v.fields.at("regions"));
        for (std::string r; std::getline(rs, r, ';');) {
          std::istringstream parts(r);
          std::vector<int> x;
          for (std::string p; std::getline(parts, p, ':');) x.push_back(std::stoi(p));
          auto& reg = s.camera.regions[static_cast<std::size_t>(s.camera.count++)];
          reg.color = static_cast<std::uint8_t>(x[0]);
          reg.pixels = static_cast<std::uint16_t>(x[1]);
          reg.cx = x[2] / 16.0;
          reg.cy = x[3] / 16.0;
          reg.min_x = static_cast<std::uint8_t>(x[4]);
          reg.max_x = static_cast<std::uint8_t>(x[5]);
          reg.min_y = static_cast<std::uint8_t>(x[6]);
          reg.max_y = static_cast<std::uint8_t>(x[7]);
        }
      }
      pfl_frame f{};
      const auto w = to_wire(s, battery);
      pfl_pack_sensor(&w, &f);
      EXPECT_EQ(vector_bytes(f, v), v.bytes);
      const auto back = from_wire(w);
      EXPECT_EQ(back.ir_adc, s.ir_adc);
      EXPECT_DOUBLE_EQ(back.pan_deg, s.pan_deg);
      EXPECT_EQ(back.camera.count, s.camera.count);
      if (s.camera.count > 0) {
        EXPECT_DOUBLE_EQ(back.camera.regions[0].cx, s.camera.regions[0].cx);
      }
      ++checked;
    } else if (v.kind == "status") {
      robot::Outcome o;
      o.duration_s = static_cast<double>(v.num("duration_ms")) / 1000;
      o.moved_m = static_cast<double>(v.num("moved_mm")) / 1000;
      o.steps = static_cast<int>(v.num("steps"));
      o.bumped = (v.num("outcome") & PFL_OUT_BUMPED) != 0;
      const pfl_status w{static_cast<std::uint8_t>(v.num("command_seq")),
                         static_cast<std::uint8_t>(v.num("state")),
                         static_cast<std::uint32_t>(v.num("duration_ms")),
                         static_cast<std::uint16_t>(v.num("moved_mm")),
                         static_cast<std::uint8_t>(v.num("steps")),
                         outcome_flags(o)};
      EXPECT_EQ(w.outcome, v.num("outcome"));
      pfl_frame f{};
      pfl_pack_status(&w, &f);
      EXPECT_EQ(vector_bytes(f, v), v.bytes);
      const auto back = from_wire(w);
      EXPECT_DOUBLE_EQ(back.moved_m, o.moved_m);
      EXPECT_EQ(back.bumped, o.bumped);
      ++checked;
    } else if (v.kind == "hello" || v.kind == "welcome") {
      pfl_frame f{};
      const auto nonce = static_cast<std::uint32_t>(v.num("nonce"));
      if (v.kind == "hello")
        pfl_pack_hello(nonce, &f);
      else
        pfl_pack_welcome(nonce, &f);
      EXPECT_EQ(vector_bytes(f, v), v.bytes);
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
}

constexpr std::uint32_t kTestSession = 0x1234;

std::vector<std::uint8_t> command_frame(std::uint8_t seq, const pfl_command& c,
                                        std::uint32_t session = kTestSession) {
  pfl_frame f{};
  pfl_pack_command(&c, &f);
  return frame_bytes(f, seq, 0, session);
}

TEST(Decoder, ACutFrameIsRejectedAndTheNextOneStillArrives) {
  const auto a = command_frame(1, {3, 3000});
  const auto b = command_frame(2, {0, 0});
  for (std::size_t cut = 1; cut < a.size(); ++cut) {
    pfl_decoder d;
    pfl_decoder_init(&d);
    std::vector<std::uint8_t> stream(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut));
    stream.insert(stream.end(), b.begin(), b.end());
    stream.insert(stream.end(), b.begin(), b.end());  // b again: at least one must get through
    std::vector<std::uint8_t> seqs;
    for (const auto byte : stream) {
      ASSERT_TRUE(pfl_decoder_push(&d, byte));
      pfl_frame f;
      while (pfl_decoder_next(&d, &f)) seqs.push_back(f.seq);
    }
    SCOPED_TRACE(cut);
    ASSERT_FALSE(seqs.empty());
    for (const auto s : seqs) EXPECT_EQ(s, 2);  // never the cut one
  }
}

// Feeds one stream through a decoder into the robot's session; returns the commands executed.
// The robot's session is opened with the id kTestSession (the "random" number is chosen so).
struct Robot {
  pfl_decoder decoder;
  pfl_robot session;
  Robot() {
    pfl_decoder_init(&decoder);
    pfl_robot_init(&session, 500, 0, nullptr);
    pfl_frame hello{};
    pfl_pack_hello(1, &hello);
    pfl_command c;
    if (pfl_robot_receive(&session, &hello, 0, kTestSession ^ 0x9E3779B1u, &c) !=
            PFL_ROBOT_SESSION ||
        session.session != kTestSession)
      std::abort();
  }
  template <typename F>
  void feed(const std::vector<std::uint8_t>& bytes, F&& executed) {
    for (const auto b : bytes) {
      if (!pfl_decoder_push(&decoder, b)) std::abort();
      pfl_frame f;
      while (pfl_decoder_next(&decoder, &f)) {
        pfl_command c;
        if (pfl_robot_receive(&session, &f, 0, 0, &c) == PFL_ROBOT_EXECUTE) executed(f.seq, c);
      }
    }
  }
};

TEST(Decoder, AMillionCorruptedCommandFramesExecuteNothingWrong) {
  std::mt19937_64 rng(20261212);
  const auto uniform = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  Robot robot;
  std::map<std::uint8_t, pfl_command> sent;  // seq → the command sent intact with it
  long wrong = 0, executed = 0, intact_executed = 0, intact_sent = 0;
  constexpr int kTrials = 1'000'000;
  std::uint8_t seq = 0;
  for (int t = 0; t < kTrials; ++t) {
    const pfl_command c{static_cast<std::uint8_t>(uniform(0, PFL_MOTION_COUNT - 1)),
                        static_cast<std::int16_t>(uniform(-18000, 18000))};
    auto bytes = command_frame(++seq, c);
    sent[seq] = c;
    switch (t % 4) {
      case 0: {  // cut anywhere, then the next frame intact
        bytes.resize(static_cast<std::size_t>(uniform(1, static_cast<int>(bytes.size()) - 1)));
        const pfl_command next{0, 0};
        const auto good = command_frame(++seq, next);
        sent[seq] = next;
        ++intact_sent;
        bytes.insert(bytes.end(), good.begin(), good.end());
        break;
      }
      case 1: {  // one to three bit errors anywhere
        const int flips = uniform(1, 3);
        std::set<int> at;
        while (static_cast<int>(at.size()) < flips)
          at.insert(uniform(0, static_cast<int>(bytes.size()) * 8 - 1));
        for (const int bit : at)
          bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        break;
      }
      case 2: {  // a burst of up to 16 bits
        const int length = uniform(2, 16),
                  start = uniform(0, static_cast<int>(bytes.size()) * 8 - length);
        for (int bit = start; bit < start + length; ++bit)
          if (bit == start || bit == start + length - 1 || uniform(0, 1))
            bytes[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        break;
      }
      default: {  // one byte replaced by another
        const auto i = static_cast<std::size_t>(uniform(0, static_cast<int>(bytes.size()) - 1));
        bytes[i] = static_cast<std::uint8_t>(bytes[i] ^ uniform(1, 255));
        break;
      }
    }
    robot.feed(bytes, [&](std::uint8_t s, const pfl_command& got) {
      ++executed;
      const auto it = sent.find(s);
      const bool right = it != sent.end() && it->second.motion == got.motion &&
                         it->second.angle_cdeg == got.angle_cdeg;
      if (!right) ++wrong;
      if (right && t % 4 == 0 && got.motion == 0 && got.angle_cdeg == 0) ++intact_executed;
    });
  }
  EXPECT_EQ(wrong, 0) << executed << " executed";
  // The intact frame after each cut one gets through (a cut that ends just before the CRC's
  // last byte can swallow the next frame's first sync byte: rare, and retransmitted).
  EXPECT_GT(intact_executed, intact_sent * 99 / 100);
  EXPECT_GT(robot.decoder.stats.crc_errors + robot.decoder.stats.header_errors, 600'000u);
}

TEST(Rc100, PacketsAsTheRobotisSdkAndResynchronisesAfterGarbage) {
  std::uint8_t p[PFL_RC100_SIZE];
  pfl_rc100_encode(0x1234, p);
  const std::vector<std::uint8_t> want{0xFF, 0x55, 0x34, 0xCB, 0x12, 0xED};
  EXPECT_EQ(std::vector<std::uint8_t>(p, p + PFL_RC100_SIZE), want);
  pfl_rc100_decoder d;
  pfl_rc100_init(&d);
  std::vector<std::uint8_t> stream{0x00, 0xFF, 0x55, 0x34, 0xCC, 0x12, 0xED};  // bad complement
  stream.insert(stream.end(), want.begin(), want.end());
  std::vector<std::uint16_t> values;
  for (const auto b : stream) {
    std::uint16_t v;
    if (pfl_rc100_push(&d, b, &v)) values.push_back(v);
  }
  EXPECT_EQ(values, std::vector<std::uint16_t>{0x1234});
  EXPECT_EQ(d.rejected, 1u);
  // Commands inside the 16 bits: channel 1, motion << 8 | degrees (pan: + 90).
  const pfl_command turn{3, 3000}, pan{6, -4000};
  EXPECT_EQ(pfl_rc100_command_word(&turn), 0x131E);
  EXPECT_EQ(pfl_rc100_command_word(&pan), 0x1632);
  pfl_command back;
  ASSERT_TRUE(pfl_rc100_parse_command(0x1632, &back));
  EXPECT_EQ(back.motion, 6);
  EXPECT_EQ(back.angle_cdeg, -4000);
  EXPECT_FALSE(pfl_rc100_parse_command(0x2123, &back));  // an IR channel, not a command
  EXPECT_FALSE(pfl_rc100_parse_command(0x19FF, &back));  // motion 9 does not exist
  EXPECT_EQ(pfl_rc100_word(PFL_RC100_IR_LEFT, 0x3FF), 0x33FF);
}

// A robot session driven frame by frame, as the PC's frames arrive.
struct Session {
  pfl_robot r{};
  std::uint32_t now = 1000;
  explicit Session(const std::uint8_t* key = nullptr) { pfl_robot_init(&r, 500, now, key); }
  pfl_robot_action hello(std::uint32_t nonce, std::uint32_t random = 77) {
    pfl_frame f{};
    pfl_pack_hello(nonce, &f);
    pfl_command c;
    return pfl_robot_receive(&r, &f, now, random, &c);
  }
  pfl_robot_action command(std::uint8_t seq, std::uint32_t session, pfl_command c = {0, 0}) {
    pfl_frame f{};
    pfl_pack_command(&c, &f);
    f.seq = seq;
    f.session = session;
    pfl_command got;
    return pfl_robot_receive(&r, &f, now, 0, &got);
  }
};

TEST(RobotSession, ExecutesACommandOnceAndStopsWhenThePcGoesQuiet) {
  Session s;
  ASSERT_EQ(s.hello(5), PFL_ROBOT_SESSION);
  const auto id = s.r.session;
  ASSERT_NE(id, 0u);
  s.now = 1010;
  EXPECT_EQ(s.command(1, id), PFL_ROBOT_EXECUTE);
  s.now = 1050;
  EXPECT_EQ(s.command(1, id), PFL_ROBOT_REPLY);  // a retransmission
  EXPECT_EQ(s.r.duplicates, 1u);
  EXPECT_EQ(s.command(2, id), PFL_ROBOT_EXECUTE);
  s.now = 1060;
  EXPECT_EQ(s.command(1, id), PFL_ROBOT_NONE);  // a late copy of an older command
  EXPECT_EQ(s.r.stale, 1u);
  EXPECT_EQ(pfl_robot_watchdog(&s.r, 1559), 0);
  EXPECT_EQ(pfl_robot_watchdog(&s.r, 1560), 1);  // 500 ms after the last frame from the PC
  EXPECT_EQ(pfl_robot_watchdog(&s.r, 1600), 0);  // once
  pfl_frame f{};
  pfl_pack_heartbeat(0, &f);
  f.session = id;
  pfl_command got;
  pfl_robot_receive(&s.r, &f, 1700, 0, &got);
  EXPECT_EQ(s.r.stopped, 0);
  // The counter wraps: only differences count.
  pfl_robot_init(&s.r, 500, 0xFFFFFF00u, nullptr);
  EXPECT_EQ(pfl_robot_watchdog(&s.r, 0x000000F0u), 0);
  EXPECT_EQ(pfl_robot_watchdog(&s.r, 0x00000200u), 1);
}

TEST(RobotSession, ARestartedPcIsObeyedOnceTheOldOneHasGoneQuiet) {
  Session s;
  ASSERT_EQ(s.hello(5), PFL_ROBOT_SESSION);
  const auto first = s.r.session;
  for (std::uint8_t q = 1; q <= 40; ++q) ASSERT_EQ(s.command(q, first), PFL_ROBOT_EXECUTE);
  // The PC restarts: a new nonce while the old session is live is refused...
  EXPECT_EQ(s.hello(6), PFL_ROBOT_NONE);
  EXPECT_EQ(s.r.refused_hellos, 1u);
  // ... and accepted once the watchdog has stopped the robot; its seq 1 is a new command.
  s.now += 500;
  ASSERT_EQ(pfl_robot_watchdog(&s.r, s.now), 1);
  ASSERT_EQ(s.hello(6, 78), PFL_ROBOT_SESSION);
  const auto second = s.r.session;
  EXPECT_NE(second, first);
  EXPECT_EQ(s.r.stopped, 0);
  EXPECT_EQ(s.command(1, second), PFL_ROBOT_EXECUTE);
  EXPECT_EQ(s.hello(6), PFL_ROBOT_WELCOME);  // its WELCOME was lost: the same session again
  EXPECT_EQ(s.r.session, second);
  // Even with the same random number a new session never reuses the last id.
  s.now += 500;
  pfl_robot_watchdog(&s.r, s.now);
  ASSERT_EQ(s.hello(7, second ^ (7u * 0x9E3779B1u)), PFL_ROBOT_SESSION);
  EXPECT_NE(s.r.session, second);
  EXPECT_NE(s.r.session, 0u);
}

TEST(RobotSession, FramesOfAnotherSessionOrOutsideTheWindowNeverExecute) {
  Session s;
  ASSERT_EQ(s.hello(5), PFL_ROBOT_SESSION);
  const auto old = s.r.session;
  for (int q = 1; q <= 255; ++q)
    ASSERT_EQ(s.command(static_cast<std::uint8_t>(q), old), PFL_ROBOT_EXECUTE);
  s.now += 500;
  pfl_robot_watchdog(&s.r, s.now);
  ASSERT_EQ(s.hello(9, 1234), PFL_ROBOT_SESSION);
  const auto current = s.r.session;
  // Replayed frames of the old session, every number, while the new PC works: none executes,
  // and the new PC is obeyed throughout.
  int executed_foreign = 0;
  for (int q = 1; q <= 200; ++q) {
    for (int replay = 0; replay < 256; ++replay)
      if (s.command(static_cast<std::uint8_t>(replay), old) != PFL_ROBOT_NONE) ++executed_foreign;
    ASSERT_EQ(s.command(static_cast<std::uint8_t>(q), current), PFL_ROBOT_EXECUTE) << q;
  }
  EXPECT_EQ(executed_foreign, 0);
  EXPECT_EQ(s.r.foreign, 200u * 256u);
  // Inside the session: a number far ahead (seq 23 while the PC is at 7) is out of the window,
  // and does not stop the next real command.
  Session t;
  ASSERT_EQ(t.hello(5), PFL_ROBOT_SESSION);
  const auto id = t.r.session;
  for (std::uint8_t q = 1; q <= 7; ++q) ASSERT_EQ(t.command(q, id), PFL_ROBOT_EXECUTE);
  EXPECT_EQ(t.command(7 + PFL_WINDOW + 1, id), PFL_ROBOT_NONE);
  EXPECT_EQ(t.command(8, id), PFL_ROBOT_EXECUTE);
  EXPECT_EQ(t.command(8 + PFL_WINDOW, id), PFL_ROBOT_EXECUTE);  // the window's edge: a PC that
                                                                // gave up on 15 commands
  // Before any session nothing but a HELLO counts.
  Session u;
  EXPECT_EQ(u.command(1, 0), PFL_ROBOT_NONE);
  EXPECT_EQ(u.command(1, 77), PFL_ROBOT_NONE);
}

TEST(RobotSession, TheAuthenticatedModeTakesOnlyTaggedFramesOfTheKey) {
  const LinkKey key{9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 1, 2, 3, 4, 5, 6};
  LinkKey other = key;
  other[15] ^= 1;
  Session s(key.data());
  // Through the encoder and decoder, as on the wire.
  const auto deliver = [&](pfl_frame f, const LinkKey* with) {
    FrameBytes bytes;
    const auto wire = encode(f, bytes, with);
    pfl_decoder d;
    pfl_decoder_init(&d);
    pfl_frame got{};
    for (const auto b : wire) pfl_decoder_push(&d, b);
    EXPECT_EQ(pfl_decoder_next(&d, &got), 1);
    pfl_command c;
    return pfl_robot_receive(&s.r, &got, s.now, 99, &c);
  };
  pfl_frame hello{};
  pfl_pack_hello(3, &hello);
  EXPECT_EQ(deliver(hello, nullptr), PFL_ROBOT_NONE);  // untagged
  EXPECT_EQ(deliver(hello, &other), PFL_ROBOT_NONE);   // another key
  EXPECT_EQ(s.r.unauthenticated, 2u);
  ASSERT_EQ(deliver(hello, &key), PFL_ROBOT_SESSION);
  pfl_frame cmd{};
  const pfl_command walk{0, 0};
  pfl_pack_command(&walk, &cmd);
  cmd.seq = 1;
  cmd.session = s.r.session;
  EXPECT_EQ(deliver(cmd, &other), PFL_ROBOT_NONE);
  EXPECT_EQ(deliver(cmd, &key), PFL_ROBOT_EXECUTE);
  // A tagged frame with one payload bit changed (and its CRC made right again) is refused.
  FrameBytes bytes;
  cmd.seq = 2;
  auto wire = encode(cmd, bytes, &key);
  std::vector<std::uint8_t> forged(wire.begin(), wire.end());
  forged[PFL_HEADER_SIZE] ^= 1;  // motion 0 -> 1
  const auto crc = pfl_crc16(forged.data() + 2, forged.size() - 4, PFL_CRC_INIT);
  forged[forged.size() - 2] = static_cast<std::uint8_t>(crc >> 8);
  forged[forged.size() - 1] = static_cast<std::uint8_t>(crc & 0xFF);
  pfl_decoder d;
  pfl_decoder_init(&d);
  for (const auto b : forged) pfl_decoder_push(&d, b);
  pfl_frame got{};
  ASSERT_EQ(pfl_decoder_next(&d, &got), 1);
  pfl_command c;
  EXPECT_EQ(pfl_robot_receive(&s.r, &got, s.now, 0, &c), PFL_ROBOT_NONE);
  EXPECT_EQ(s.r.unauthenticated, 4u);
}

TEST(SipHash, AgreesWithLibsodiumOnRandomKeysAndMessages) {
  ASSERT_GE(sodium_init(), 0);
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    std::uint8_t key[crypto_shorthash_siphash24_KEYBYTES];
    for (auto& k : key) k = static_cast<std::uint8_t>(rng());
    std::vector<std::uint8_t> message(static_cast<std::size_t>(trial % 131));
    for (auto& m : message) m = static_cast<std::uint8_t>(rng());
    std::uint8_t want[crypto_shorthash_siphash24_BYTES];
    crypto_shorthash_siphash24(want, message.data(), message.size(), key);
    const auto got = pfl_siphash24(key, message.data(), message.size());
    for (int i = 0; i < 8; ++i)
      ASSERT_EQ(want[i], static_cast<std::uint8_t>(got >> (8 * i))) << trial;
  }
}

}  // namespace
}  // namespace pfnav::link
