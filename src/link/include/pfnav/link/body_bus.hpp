#pragma once
// The simulated body as a device on the firmware's body bus: `pfnav robot --body-bus URI`. The
// robot's firmware running in QEMU (firmware/, board qemu) is the Dynamixel master on its second
// UART; this end answers as the virtual body device of firmware/include/pfnav_dxl.h
// (docs/body-bus.md): a motion written with BODY_GO runs on the body in one go and reads RUNNING
// until its simulated duration has passed (divided by the speed), then DONE with its outcome;
// the sensor block is the body's sensing now. A stop (the firmware's watchdog) ends the motion
// ABORTED; a new session's stop also puts the body back at the world's start. Every stop and
// what the firmware reports of itself are logged.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <ostream>

#include "pfnav/link/transport.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav_dxl.h"

namespace pfnav::link {

// The names of the firmware's counters (body_firmware_stat's order), as logged.
inline constexpr std::array<const char*, BODY_FW_COUNT> kFirmwareStatNames{
    "frames",         "crc_errors", "header_errors",  "dropped_bytes", "commands",
    "duplicates",     "stale",      "watchdog_stops", "sessions",      "foreign",
    "refused_hellos", "bus_errors", "rx_overruns"};

struct BodyBusStats {
  std::uint64_t packets = 0, checksum_errors = 0, dropped_bytes = 0, other_ids = 0, errors = 0;
  std::uint64_t motions = 0, watchdog_stops = 0, sessions = 0;
  bool firmware_reported = false;
  std::array<std::uint32_t, BODY_FW_COUNT> firmware{};  // the firmware's last report
};

class BodyBusServer {
 public:
  // speed: whole simulated seconds per wall second (the firmware's clock multiplies by it).
  // log: one line per stop and per session (nullptr: none).
  BodyBusServer(Transport& transport, robot::Body& body, int speed, std::ostream* log = nullptr);
  // Serves until `stop` is set (checked at least every 5 ms).
  void serve(const std::atomic<bool>& stop);
  const BodyBusStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  void handle(const dxl_packet& p);
  void answer(std::uint8_t error, const std::uint8_t* data, std::size_t count);
  bool read(std::size_t address, std::size_t count, std::uint8_t* out);
  bool write(std::size_t address, const std::uint8_t* data, std::size_t count);
  void control(std::uint8_t code);
  void refresh_state();
  void note(const char* what);

  Transport& transport_;
  robot::Body& body_;
  int speed_;
  std::ostream* log_;
  dxl_decoder decoder_{};
  std::array<std::uint8_t, BODY_TABLE_SIZE> table_{};
  bool running_ = false;
  robot::Outcome outcome_{};
  Clock::time_point motion_end_{};
  BodyBusStats stats_;
};

}  // namespace pfnav::link
