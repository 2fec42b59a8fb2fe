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
  pfl_robot_init(&session_, static_cast<std::uint32_t>(std::max(1.0, std::round(watchdog_ms))), 0);
  next_sensors_ = start_;
}

std::uint32_t RobotEmulator::now_ms() const {
  return static_cast<std::uint32_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count());
}

EmulatorStats RobotEmulator::stats() const {
  return {session_.commands,
          session_.duplicates,
          session_.rejected,
          session_.watchdog_stops,
          aborted_,
          frames_sent_,
          decoder_.stats.crc_errors,
          decoder_.stats.dropped_bytes};
}

void RobotEmulator::send(pfl_frame& f) {
  FrameBytes bytes;
  transport_.send(encode(f, bytes));
  ++frames_sent_;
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
    wait = std::min(wait, until(next_sensors_));
    if (running_) wait = std::min(wait, until(motion_end_));
    const std::size_t n = transport_.receive(buffer, wait);
    for (std::size_t i = 0; i < n; ++i) {
      pfl_decoder_push(&decoder_, buffer[i]);
      pfl_frame f;
      while (pfl_decoder_next(&decoder_, &f)) {
        pfl_command c{};
        switch (pfl_robot_receive(&session_, &f, now_ms(), &c)) {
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
    }
    if (pfl_robot_watchdog(&session_, now_ms()) && running_) {
      ++aborted_;
      finish(PFL_OUT_ABORTED);
    }
    if (running_ && Clock::now() >= motion_end_) finish(0);
    if (Clock::now() >= next_sensors_) send_sensors();
  }
}

}  // namespace pfnav::link
