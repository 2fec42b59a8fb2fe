#pragma once
// The PC's side of the link: a RobotPort that drives a robot through a byte transport. A
// command is sent with a new sequence number and retransmitted until the robot's status says it
// is done (the robot executes it once and repeats its status); the latest sensor frame answers
// sense(). connect() opens a session (a HELLO with a fresh nonce, answered by the robot's
// WELCOME with the session's id); frames of any other session are ignored and counted. No valid
// frame for `lost_after` makes link_ok() false — the robust net's hold places — and a command
// the robot does not acknowledge for `give_up` comes back refused; when the robot is heard then,
// but only in another session, it no longer knows this one (it restarted, or another PC took
// it), and execute() throws a LinkError saying so.

#include <chrono>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/transport.hpp"
#include "pfnav/link/wire.hpp"
#include "pfnav/robot_api/robot_port.hpp"
#include "pfnav_link.h"

namespace pfnav::link {

struct LinkOptions {
  std::chrono::milliseconds retransmit{40};    // resend a command the robot has not acknowledged
  std::chrono::milliseconds poll{150};         // ask again for the status of a running command
  std::chrono::milliseconds heartbeat{100};    // when idle, so that the robot's watchdog is fed
  std::chrono::milliseconds lost_after{500};   // no valid frame: link_ok() false
  std::chrono::milliseconds give_up{8000};     // a command unanswered this long: refused
  std::chrono::milliseconds fresh_frame{250};  // sense(): wait for a frame sent after the motion
  std::optional<LinkKey> key;                  // the authenticated mode: every frame tagged

  // For an emulator running `speed` times faster than real time: every timer shorter by as
  // much (at least 1 ms), so that the link behaves as it would in the robot's time.
  LinkOptions scaled(double speed) const;
};

struct LinkStats {
  std::uint64_t commands = 0, retransmissions = 0, frames_sent = 0, frames_received = 0,
                crc_errors = 0, header_errors = 0, dropped_bytes = 0, rejected = 0,
                duplicate_statuses = 0, link_losses = 0, given_up = 0, stale_frames = 0,
                frames_missed = 0;    // gaps in the robot's sequence numbers: its frames lost
  std::uint64_t foreign_frames = 0;   // of another session: a replay, an earlier robot session
  std::uint64_t unauthenticated = 0;  // with a key: frames without a right tag
  double rtt_sum_ms = 0, rtt_max_ms = 0;
  std::uint64_t rtt_samples = 0;  // first transmissions answered (Karn: no retransmitted ones)
  std::vector<std::pair<std::string, double>> named() const;
};

// The link cannot go on: the robot hears the PC but does not acknowledge its commands. A
// diagnostic naming the link (exit 2 at the command line, like "no robot answers").
class LinkError : public InputError {
 public:
  LinkError(const std::string& link, const std::string& message)
      : InputError(Diagnostic{link, {}, "link", message, {}}) {}
};

class LinkedRobot final : public robot::RobotPort {
 public:
  explicit LinkedRobot(Transport& transport, LinkOptions options = {});

  robot::Outcome execute(const robot::Command& c) override;
  robot::SensorFrame sense() override;
  double time_s() const override { return latest_.time_s; }
  bool link_ok() const override;
  const LinkStats& stats() const;
  std::vector<std::pair<std::string, double>> link_statistics() const override {
    return stats().named();
  }
  // Opens a session: HELLOs until the robot's WELCOME echoes this PC's nonce, then waits for
  // the session's first sensor frame. False when that does not happen within `timeout` (no
  // robot, or one whose session another live PC holds).
  bool connect(std::chrono::milliseconds timeout);
  std::uint32_t session() const { return session_; }

 private:
  using Clock = std::chrono::steady_clock;
  void send_frame(pfl_frame& f);
  void send_command();
  void transmit(pfl_frame& f);
  void heartbeat_if_due();
  void pump(std::chrono::milliseconds wait);
  void handle(const pfl_frame& f);

  Transport& transport_;
  LinkOptions o_;
  pfl_decoder decoder_{};
  std::uint32_t session_ = 0, nonce_ = 0;
  std::uint8_t tx_seq_ = 0, command_seq_ = 0, last_rx_seq_ = 0;
  bool heard_ = false;  // a first frame came (its seq starts the gap count)
  pfl_command pending_{};
  bool waiting_ = false, acknowledged_ = false, done_ = false, retransmitted_ = false;
  pfl_status status_{};
  robot::SensorFrame latest_;
  std::uint64_t frames_ = 0, wanted_ = 0, returned_ = 0;  // sensor frames received
  bool had_link_ = false;
  Clock::time_point last_rx_{}, last_tx_{}, first_tx_{}, last_answer_{}, last_foreign_{};
  mutable LinkStats stats_;
};

}  // namespace pfnav::link
