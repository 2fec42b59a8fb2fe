#pragma once
// The compatibility mode for the stock Robotis link (docs/protocol.md): RC-100 packets of 16
// bits, a 4-bit channel and a 12-bit value each, so that a CM-530 running a RoboPlus Task
// program can be driven without our firmware. Rc100Robot is the PC's side (a RobotPort);
// Rc100Emulator is the Task program's side around the simulated body, for tests and
// `pfnav robot --protocol rc100`.
//
// What this mode cannot do (no sequence numbers, no CRC, no acknowledgements): a lost command is
// reported refused after a wait (twice the motion's nominal duration and a second, at most the
// status timeout: robot::status_wait_s) and never resent (a resent one might run twice) but for
// a pan, which goes to an absolute angle and is sent up to three times (robot::repeatable); a
// lost status makes a motion look refused, and the camera is taken to point where the last
// status it got says; a sensor snapshot is five packets and can tear; the
// distance walked is the motion's nominal length; there is no watchdog.

#include <array>
#include <atomic>
#include <chrono>

#include "pfnav/link/transport.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/robot/body_params.hpp"
#include "pfnav/robot_api/robot_port.hpp"
#include "pfnav_link.h"

namespace pfnav::link {

// The status packet (channel 7): bit 11 done, bits 0-4 the outcome flags (PFL_OUT_FELL ...
// PFL_OUT_REFUSED), bits 5-10 the duration in quarter seconds (at most 15.75 s).
std::uint16_t rc100_status_word(const robot::Outcome& o);
robot::Outcome rc100_outcome(std::uint16_t word);

class Rc100Robot final : public robot::RobotPort {
 public:
  // `motions`: the nominal walk lengths (the Task program cannot measure them); `speed`: as
  // for the emulator (time runs that much faster).
  Rc100Robot(Transport& transport, const robot::MotionTimes& motions, double speed = 1,
             std::chrono::milliseconds status_timeout = std::chrono::milliseconds(15000));
  robot::Outcome execute(const robot::Command& c) override;
  robot::SensorFrame sense() override;
  double time_s() const override;
  bool link_ok() const override;
  bool connect(std::chrono::milliseconds timeout);
  std::uint64_t packets() const { return decoder_.packets; }
  std::vector<std::pair<std::string, double>> link_statistics() const override {
    return {{"packets", static_cast<double>(decoder_.packets)},
            {"rejected", static_cast<double>(decoder_.rejected)},
            {"dropped_bytes", static_cast<double>(decoder_.dropped_bytes)}};
  }
  std::uint64_t rejected() const { return decoder_.rejected; }

 private:
  using Clock = std::chrono::steady_clock;
  void pump(std::chrono::milliseconds wait);
  void send_word(std::uint16_t w);

  Transport& transport_;
  robot::MotionTimes motions_;
  double speed_;
  std::chrono::milliseconds status_timeout_;
  pfl_rc100_decoder decoder_{};
  std::array<std::uint16_t, 8> channel_{};  // the latest value of each channel
  std::uint64_t sensor_words_ = 0;
  bool status_seen_ = false;
  std::uint16_t status_ = 0;
  double pan_deg_ = 0;
  bool fallen_ = false;  // from the last status: fell, until a get-up is done
  Clock::time_point start_, last_rx_;
};

class Rc100Emulator {
 public:
  Rc100Emulator(Transport& transport, robot::Body& body, double speed = 1);
  void serve(const std::atomic<bool>& stop);
  std::uint64_t commands() const { return commands_; }
  std::uint64_t rejected() const { return decoder_.rejected; }

 private:
  using Clock = std::chrono::steady_clock;
  void send_word(std::uint16_t w);
  void send_sensors();

  Transport& transport_;
  robot::Body& body_;
  double speed_;
  pfl_rc100_decoder decoder_{};
  bool running_ = false;
  robot::Outcome outcome_{};
  Clock::time_point motion_end_{}, next_sensors_{};
  std::uint64_t commands_ = 0;
};

}  // namespace pfnav::link
