#pragma once
// The robot's side of the link around the simulated body: `pfnav robot --listen URI`. It runs
// the firmware library's session (firmware/), so the PC talks to exactly what the CM-530 would
// run: a command executes once however often it is retransmitted, its status is repeated on
// request, sensor frames stream, and the watchdog stops the robot when the PC goes quiet. Time
// runs `speed` times faster than the wall clock: a motion's status comes after its simulated
// duration divided by the speed.
//
// Sessions (docs/protocol.md): a PC's HELLO opens one when the robot is free (or its last PC
// went quiet); the body is reset to the world's start, the transport pinned to that PC, and only
// that session's frames count. A UDP datagram from anyone else can at most open a session on a
// free robot; it is counted (foreign_sources) and answered by nothing else.
//
// The simulated body moves in one go when a motion starts; a watchdog stop ends the motion's
// wait and flags the status ABORTED, and the body stays where the motion left it (a real
// robot stops part way).

#include <atomic>
#include <chrono>
#include <optional>
#include <random>

#include "pfnav/link/transport.hpp"
#include "pfnav/link/wire.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav_link.h"

namespace pfnav::link {

struct EmulatorOptions {
  double speed = 1;                         // simulated seconds per wall second
  std::chrono::milliseconds watchdog{500};  // no command or heartbeat (robot time): stop
  double sensor_period_s = 0.038;           // simulated: the Sharp's measurement period
  std::optional<LinkKey> key;               // the authenticated mode: every frame tagged
};

struct EmulatorStats {
  std::uint64_t commands = 0, duplicates = 0, stale = 0, rejected = 0, watchdog_stops = 0,
                aborted = 0, frames_sent = 0, crc_errors = 0, dropped_bytes = 0, sessions = 0,
                foreign = 0, refused_hellos = 0, unauthenticated = 0, foreign_sources = 0;
};

class RobotEmulator {
 public:
  RobotEmulator(Transport& transport, robot::Body& body, EmulatorOptions options = {});
  // Serves until `stop` is set (checked at least every 5 ms).
  void serve(const std::atomic<bool>& stop);
  EmulatorStats stats() const;
  bool stopped_by_watchdog() const { return session_.stopped != 0; }

 private:
  using Clock = std::chrono::steady_clock;
  void send(pfl_frame& f);
  void send_sensors();
  void finish(std::uint8_t extra_flags);
  void receive(const pfl_frame& f, bool from_peer);
  void start_session();
  std::uint32_t now_ms() const;

  Transport& transport_;
  robot::Body& body_;
  EmulatorOptions o_;
  pfl_decoder decoder_{}, stranger_{};
  pfl_robot session_{};
  Clock::time_point start_;
  bool running_ = false;
  robot::Outcome outcome_{};
  Clock::time_point motion_end_{}, next_sensors_{};
  std::uint64_t frames_sent_ = 0, aborted_ = 0, foreign_sources_ = 0;
  std::mt19937 random_{std::random_device{}()};  // session ids: never the same twice
};

}  // namespace pfnav::link
