#include "pfnav/link/emulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {

RobotEmulator::RobotEmulator(Transport& transport, robot::Body& body, EmulatorOptions options)
    : transport_(transport), body_(body), o_(options), start_(Clock::now()) {
  o_.speed = std::max(o_.speed, 1e-3);
  pfl_decoder_init(&decoder_);
  // The session counts wall milliseconds; the watchdog is in the robot's time.
  const double watchdog_ms = static_cast<double>(o_.watchdog.count()) / o_.speed;
  pfl_robot_init(&session_, static_cast<std::uint32_t>(std::max(1.0, std::round(watchdog_ms))), 0,
                 o_.key ? o_.key->data() : nullptr);
  next_sensors_ = start_;
}

std::uint32_t RobotEmulator::now_ms() const {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count());
}

EmulatorStats RobotEmulator::stats() const {
  EmulatorStats s;
  s.commands = session_.commands;
  s.duplicates = session_.duplicates;
  s.stale = session_.stale;
  s.rejected = session_.rejected;
  s.watchdog_stops = session_.watchdog_stops;
  s.aborted = aborted_;
  s.frames_sent = frames_sent_;
  s.crc_errors = decoder_.stats.crc_errors;
  s.dropped_bytes = decoder_.stats.dropped_bytes;
  s.sessions = session_.sessions;
  s.foreign = session_.foreign;
  s.refused_hellos = session_.refused_hellos;
  s.unauthenticated = session_.unauthenticated;
  s.foreign_sources = foreign_sources_;
  return s;
}

void RobotEmulator::send(pfl_frame& f) {
  FrameBytes bytes;
  transport_.send(encode(f, bytes, o_.key ? &*o_.key : nullptr));
  ++frames_sent_;
}

void RobotEmulator::start_session() {
  // A new PC: whatever the last one started ends here, and the robot is back at the start.
  if (running_) ++aborted_;
  running_ = false;
  body_.reset();
  transport_.pin_peer();
  pfl_frame w{};
  pfl_robot_welcome_frame(&session_, &w);
  send(w);
  send_sensors();
}

void RobotEmulator::receive(const pfl_frame& f, bool from_peer) {
  // Another sender may only ask for a session (a restarted PC has a new address).
  if (!from_peer && f.type != PFL_HELLO) {
    ++foreign_sources_;
    return;
  }
  pfl_command c{};
  const auto action =
      pfl_robot_receive(&session_, &f, now_ms(), static_cast<std::uint32_t>(random_()), &c);
  if (!from_peer && action != PFL_ROBOT_SESSION) {
    ++foreign_sources_;
    return;
  }
  switch (action) {
    case PFL_ROBOT_SESSION:
      start_session();
      break;
    case PFL_ROBOT_WELCOME: {
      pfl_frame w{};
      pfl_robot_welcome_frame(&session_, &w);
      send(w);
      break;
    }
    case PFL_ROBOT_EXECUTE: {
      // A new command while one runs: the PC gave up on the old one (its status can no
      // longer be asked for), so it just ends here.
      if (running_) ++aborted_;
      const auto command = from_wire(c);
      outcome_ = body_.execute(*command);
      running_ = true;
      motion_end_ =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(outcome_.duration_s / o_.speed));
      pfl_frame s{};
      pfl_robot_status_frame(&session_, &s);
      send(s);
      break;
    }
    case PFL_ROBOT_REPLY: {
      pfl_frame s{};
      pfl_robot_status_frame(&session_, &s);
      send(s);
      break;
    }
    case PFL_ROBOT_NONE:
      break;
  }
}

void RobotEmulator::send_sensors() {
  auto s = to_wire(body_.sense());
  if (session_.stopped) s.flags |= PFL_FLAG_STOPPED;
  pfl_frame f{};
  pfl_robot_sensor_frame(&session_, &s, &f);
  send(f);
  const auto period = std::chrono::duration<double>(o_.sensor_period_s / o_.speed);
  next_sensors_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::max(period, std::chrono::duration<double>(0.002)));
}

void RobotEmulator::finish(std::uint8_t extra_flags) {
  running_ = false;
  const auto& o = outcome_;
  pfl_robot_finish(&session_, static_cast<std::uint32_t>(std::lround(o.duration_s * 1000)),
                   static_cast<std::uint16_t>(std::lround(std::clamp(o.moved_m, 0.0, 60.0) * 1000)),
                   static_cast<std::uint8_t>(std::clamp(o.steps, 0, 255)),
                   static_cast<std::uint8_t>(outcome_flags(o) | extra_flags));
  pfl_frame f{};
  pfl_robot_status_frame(&session_, &f);
  send(f);
  send_sensors();  // what the robot senses now that the motion is over
}

void RobotEmulator::serve(const std::atomic<bool>& stop) {
  std::array<std::uint8_t, 512> buffer;
  while (!stop.load(std::memory_order_relaxed)) {
    auto wait = std::chrono::milliseconds(5);
    const auto now = Clock::now();
    const auto until = [&](Clock::time_point t) {
      return std::chrono::ceil<std::chrono::milliseconds>(std::max(t - now, Clock::duration{}));
    };
    if (session_.session != 0) wait = std::min(wait, until(next_sensors_));
    if (running_) wait = std::min(wait, until(motion_end_));
    const std::size_t n = transport_.receive(buffer, wait);
    const bool from_peer = transport_.from_peer();
    // A stranger's datagram is decoded on its own: its bytes never mix with the peer's stream.
    if (!from_peer) pfl_decoder_init(&stranger_);
    auto& decoder = from_peer ? decoder_ : stranger_;
    for (std::size_t i = 0; i < n; ++i) {
      pfl_decoder_push(&decoder, buffer[i]);
      pfl_frame f;
      while (pfl_decoder_next(&decoder, &f)) receive(f, from_peer);
    }
    if (session_.session == 0) continue;  // nobody to talk to yet
    if (pfl_robot_watchdog(&session_, now_ms()) && running_) {
      ++aborted_;
      finish(PFL_OUT_ABORTED);
    }
    if (running_ && Clock::now() >= motion_end_) finish(0);
    if (Clock::now() >= next_sensors_) send_sensors();
  }
}

}  // namespace pfnav::link
