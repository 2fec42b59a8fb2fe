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

std::vector<std::uint8_t> frame_bytes(pfl_frame f, long seq, long ack) {
  f.seq = static_cast<std::uint8_t>(seq);
  f.ack = static_cast<std::uint8_t>(ack);
  FrameBytes out;
  const auto s = encode(f, out);
  return {s.begin(), s.end()};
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
      EXPECT_EQ(frame_bytes(f, v.num("seq"), v.num("ack")), v.bytes);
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
      EXPECT_EQ(frame_bytes(f, v.num("seq"), v.num("ack")), v.bytes);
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
      EXPECT_EQ(frame_bytes(f, v.num("seq"), v.num("ack")), v.bytes);
      const auto back = from_wire(w);
      EXPECT_DOUBLE_EQ(back.moved_m, o.moved_m);
      EXPECT_EQ(back.bumped, o.bumped);
      ++checked;
    }
  }
  EXPECT_GE(checked, 7);
}

std::vector<std::uint8_t> command_frame(std::uint8_t seq, const pfl_command& c) {
  pfl_frame f{};
  pfl_pack_command(&c, &f);
  return frame_bytes(f, seq, 0);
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
struct Robot {
  pfl_decoder decoder;
  pfl_robot session;
  Robot() {
    pfl_decoder_init(&decoder);
    pfl_robot_init(&session, 500, 0);
  }
  template <typename F>
  void feed(const std::vector<std::uint8_t>& bytes, F&& executed) {
    for (const auto b : bytes) {
      if (!pfl_decoder_push(&decoder, b)) std::abort();
      pfl_frame f;
      while (pfl_decoder_next(&decoder, &f)) {
        pfl_command c;
        if (pfl_robot_receive(&session, &f, 0, &c) == PFL_ROBOT_EXECUTE) executed(f.seq, c);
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

TEST(RobotSession, ExecutesACommandOnceAndStopsWhenThePcGoesQuiet) {
  pfl_robot r;
  pfl_robot_init(&r, 500, 1000);
  pfl_frame f{};
  const pfl_command c{0, 0};
  pfl_pack_command(&c, &f);
  f.seq = 9;
  pfl_command got;
  EXPECT_EQ(pfl_robot_receive(&r, &f, 1010, &got), PFL_ROBOT_EXECUTE);
  EXPECT_EQ(pfl_robot_receive(&r, &f, 1050, &got), PFL_ROBOT_REPLY);  // a retransmission
  EXPECT_EQ(r.duplicates, 1u);
  f.seq = 8;  // a late copy of an older command: never executed
  EXPECT_EQ(pfl_robot_receive(&r, &f, 1060, &got), PFL_ROBOT_NONE);
  EXPECT_EQ(r.stale, 1u);
  f.seq = 9;
  EXPECT_EQ(pfl_robot_watchdog(&r, 1559), 0);
  EXPECT_EQ(pfl_robot_watchdog(&r, 1560), 1);  // 500 ms after the last frame from the PC
  EXPECT_EQ(pfl_robot_watchdog(&r, 1600), 0);  // once
  pfl_pack_heartbeat(0, &f);
  pfl_robot_receive(&r, &f, 1700, &got);
  EXPECT_EQ(r.stopped, 0);
  // The counter wraps: only differences count.
  pfl_robot_init(&r, 500, 0xFFFFFF00u);
  EXPECT_EQ(pfl_robot_watchdog(&r, 0x000000F0u), 0);
  EXPECT_EQ(pfl_robot_watchdog(&r, 0x00000200u), 1);
}

}  // namespace
}  // namespace pfnav::link
