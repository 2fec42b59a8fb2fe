#pragma once
// Fault injection on a link (YAML profiles in models/link-*.yaml, docs/protocol.md): bursty
// loss by a two-state Gilbert–Elliott channel, bit errors, duplication, reordering, delay and
// jitter, outages of seconds, dropped serial bytes. Applied to what one side sends; put one on
// each side for both directions.

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pfnav/link/transport.hpp"

namespace pfnav::link {

struct LinkFaults {
  std::string name = "none";
  // Gilbert–Elliott, one step per frame: Good loses good_loss of the frames, Bad bad_loss; the
  // channel goes bad with p_enter_bad and recovers with p_leave_bad.
  double good_loss = 0, bad_loss = 0, p_enter_bad = 0, p_leave_bad = 1;
  double bit_error_rate = 0;  // per bit
  double duplicate = 0;       // a frame sent twice
  double reorder = 0;         // a frame held back 30 ms, so that the next ones overtake it
  double delay_ms = 0, jitter_ms = 0;
  double outage_every_s = 0, outage_s = 0;  // mean time between outages (exponential); length
  double byte_drop = 0;                     // each byte lost (a UART overrun)

  bool any() const;
  // The long-run fraction of frames the Gilbert–Elliott channel loses.
  double mean_loss() const;
};

// `none`, a shipped name (models/link-NAME.yaml) or a file; InputError with file:line:col.
LinkFaults read_link_faults(const std::string& name_or_path);
LinkFaults parse_link_faults(const std::string& yaml_text, const std::string& file);

struct FaultStats {
  std::uint64_t frames = 0, lost = 0, corrupted = 0, duplicated = 0, reordered = 0,
                outage_losses = 0, bytes_dropped = 0, outages = 0;
};

class FaultyTransport final : public Transport {
 public:
  // Delays and outages are in the robot's time: `speed` times shorter on the wall clock.
  FaultyTransport(std::unique_ptr<Transport> inner, LinkFaults faults, std::uint64_t seed,
                  double speed = 1);
  void send(std::span<const std::uint8_t> bytes) override;
  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  std::string describe() const override;
  bool from_peer() const override { return inner_->from_peer(); }
  void pin_peer() override { inner_->pin_peer(); }
  std::string peer() const override { return inner_->peer(); }
  const FaultStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Pending {
    Clock::time_point due;
    std::vector<std::uint8_t> bytes;
  };
  bool chance(double p);
  bool in_outage(Clock::time_point now);
  void schedule(std::vector<std::uint8_t> bytes, Clock::time_point now, double extra_ms);
  void flush(Clock::time_point now);

  Clock::duration wall(double robot_seconds) const;

  std::unique_ptr<Transport> inner_;
  LinkFaults f_;
  double speed_;
  std::mt19937_64 rng_;
  bool bad_ = false;
  Clock::time_point next_outage_{}, outage_end_{};
  std::deque<Pending> pending_;
  FaultStats stats_;
};

}  // namespace pfnav::link
