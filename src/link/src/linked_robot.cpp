#include "pfnav/link/linked_robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {

LinkOptions LinkOptions::scaled(double speed) const {
  const auto scale = [&](std::chrono::milliseconds t) {
    return std::max(std::chrono::milliseconds(1),
                    std::chrono::milliseconds(std::lround(static_cast<double>(t.count()) / speed)));
  };
  return {scale(retransmit),  scale(poll), scale(heartbeat), scale(lost_after), scale(give_up),
          scale(fresh_frame), key};
}

std::vector<std::pair<std::string, double>> LinkStats::named() const {
  return {{"commands", static_cast<double>(commands)},
          {"retransmissions", static_cast<double>(retransmissions)},
          {"frames_sent", static_cast<double>(frames_sent)},
          {"frames_received", static_cast<double>(frames_received)},
          {"crc_errors", static_cast<double>(crc_errors)},
          {"header_errors", static_cast<double>(header_errors)},
          {"dropped_bytes", static_cast<double>(dropped_bytes)},
          {"rejected", static_cast<double>(rejected)},
          {"duplicate_statuses", static_cast<double>(duplicate_statuses)},
          {"link_losses", static_cast<double>(link_losses)},
          {"frames_missed", static_cast<double>(frames_missed)},
          {"loss", frames_missed + frames_received > 0
                       ? static_cast<double>(frames_missed) /
                             static_cast<double>(frames_missed + frames_received)
                       : 0.0},
          {"given_up", static_cast<double>(given_up)},
          {"foreign_frames", static_cast<double>(foreign_frames)},
          {"unauthenticated", static_cast<double>(unauthenticated)},
          {"rtt_mean_ms", rtt_samples ? rtt_sum_ms / static_cast<double>(rtt_samples) : 0.0},
          {"rtt_max_ms", rtt_max_ms}};
}

LinkedRobot::LinkedRobot(Transport& transport, LinkOptions options)
    : transport_(transport), o_(options) {
  pfl_decoder_init(&decoder_);
  last_rx_ = last_tx_ = last_foreign_ = Clock::now() - o_.lost_after;
}

const LinkStats& LinkedRobot::stats() const {
  stats_.crc_errors = decoder_.stats.crc_errors;
  stats_.header_errors = decoder_.stats.header_errors;
  stats_.dropped_bytes = decoder_.stats.dropped_bytes;
  return stats_;
}

bool LinkedRobot::link_ok() const {
  return Clock::now() - last_rx_ < o_.lost_after;
}

void LinkedRobot::send_frame(pfl_frame& f) {
  f.seq = tx_seq_++;
  transmit(f);
}

void LinkedRobot::send_command() {
  pfl_frame f{};
  pfl_pack_command(&pending_, &f);
  // The command's own seq, the same in every retransmission: the robot's duplicate filter.
  f.seq = command_seq_;
  transmit(f);
}

void LinkedRobot::transmit(pfl_frame& f) {
  f.ack = last_rx_seq_;
  if (f.type != PFL_HELLO) f.session = session_;
  FrameBytes bytes;
  transport_.send(encode(f, bytes, o_.key ? &*o_.key : nullptr));
  ++stats_.frames_sent;
  last_tx_ = Clock::now();
}

void LinkedRobot::heartbeat_if_due() {
  if (Clock::now() - last_tx_ < o_.heartbeat) return;
  pfl_frame f{};
  pfl_pack_heartbeat(static_cast<std::uint32_t>(latest_.time_s * 1000), &f);
  send_frame(f);
}

void LinkedRobot::handle(const pfl_frame& f) {
  if (o_.key && !pfl_authentic(&f, o_.key->data())) {
    ++stats_.unauthenticated;
    return;
  }
  std::uint32_t nonce = 0;
  if (session_ == 0 && pfl_unpack_welcome(&f, &nonce) && nonce == nonce_) {
    session_ = f.session;  // ours: the WELCOME echoes this PC's nonce
    heard_ = false;        // the robot's numbering of this session starts the gap count
  }
  if (session_ == 0 || f.session != session_) {
    ++stats_.foreign_frames;
    last_foreign_ = Clock::now();
    return;
  }
  ++stats_.frames_received;
  // The robot numbers every frame it sends: a gap is frames lost on the way (a repeat or a
  // late one, "behind" the last, is not).
  const auto gap = static_cast<std::uint8_t>(f.seq - last_rx_seq_ - 1);
  if (heard_ && gap < 128) stats_.frames_missed += gap;
  if (!heard_ || gap < 128) last_rx_seq_ = f.seq;
  heard_ = true;
  switch (f.type) {
    case PFL_SENSOR: {
      pfl_sensor s{};
      if (!pfl_unpack_sensor(&f, &s)) break;
      latest_ = from_wire(s);
      ++frames_;
      last_rx_ = Clock::now();
      return;
    }
    case PFL_STATUS: {
      pfl_status s{};
      if (!pfl_unpack_status(&f, &s)) break;
      last_rx_ = Clock::now();
      if (!waiting_ || s.command_seq != command_seq_) {
        ++stats_.duplicate_statuses;  // about an older command, or repeated
        return;
      }
      last_answer_ = Clock::now();
      if (!acknowledged_ && !retransmitted_) {
        const double ms =
            std::chrono::duration<double, std::milli>(Clock::now() - first_tx_).count();
        stats_.rtt_sum_ms += ms;
        stats_.rtt_max_ms = std::max(stats_.rtt_max_ms, ms);
        ++stats_.rtt_samples;
      }
      acknowledged_ = true;
      if (s.state == PFL_DONE) {
        status_ = s;
        done_ = true;
        waiting_ = false;
        wanted_ = frames_ + 1;  // sense() answers with a frame sent after the motion
      }
      return;
    }
    case PFL_HEARTBEAT: {
      std::uint32_t t = 0;
      if (!pfl_unpack_heartbeat(&f, &t)) break;
      last_rx_ = Clock::now();
      return;
    }
    case PFL_WELCOME:
      if (!pfl_unpack_welcome(&f, &nonce)) break;
      last_rx_ = Clock::now();
      return;
    default:
      break;
  }
  ++stats_.rejected;  // a frame with a good CRC but impossible fields
}

void LinkedRobot::pump(std::chrono::milliseconds wait) {
  std::array<std::uint8_t, 512> buffer;
  const bool was_ok = link_ok();
  const std::size_t n = transport_.receive(buffer, wait);
  for (std::size_t i = 0; i < n; ++i) {
    if (!pfl_decoder_push(&decoder_, buffer[i])) {
      pfl_frame f;
      while (pfl_decoder_next(&decoder_, &f)) handle(f);
      pfl_decoder_push(&decoder_, buffer[i]);
    }
    pfl_frame f;
    while (pfl_decoder_next(&decoder_, &f)) handle(f);
  }
  if (!link_ok() && (was_ok || had_link_)) {
    if (had_link_) ++stats_.link_losses;
    had_link_ = false;
  } else if (link_ok()) {
    had_link_ = true;
  }
}

bool LinkedRobot::connect(std::chrono::milliseconds timeout) {
  // A fresh nonce per PC start: an old WELCOME (captured, or late) cannot answer this HELLO.
  std::random_device entropy;
  do nonce_ = entropy();
  while (nonce_ == 0);
  session_ = 0;
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (session_ == 0 && Clock::now() - last_tx_ >= o_.retransmit) {
      pfl_frame f{};
      pfl_pack_hello(nonce_, &f);
      send_frame(f);
    } else if (session_ != 0) {
      heartbeat_if_due();
    }
    pump(std::chrono::milliseconds(5));
    if (session_ != 0 && frames_ > 0) return true;
  }
  return false;
}

robot::Outcome LinkedRobot::execute(const robot::Command& c) {
  pending_ = to_wire(c);
  ++command_seq_;
  ++stats_.commands;
  waiting_ = true;
  acknowledged_ = done_ = retransmitted_ = false;
  first_tx_ = last_answer_ = Clock::now();
  send_command();
  for (;;) {
    const auto since_tx =
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - last_tx_);
    const auto interval = acknowledged_ ? o_.poll : o_.retransmit;
    if (since_tx >= interval) {
      send_command();  // again: the robot answers with the status, it does not execute twice
      if (!acknowledged_) {
        retransmitted_ = true;
        ++stats_.retransmissions;
      }
    }
    pump(interval - std::min(interval, since_tx) + std::chrono::milliseconds(1));
    if (done_) return from_wire(status_);
    if (Clock::now() - last_answer_ >= o_.give_up) {
      waiting_ = false;
      ++stats_.given_up;
      // The robot is heard, but in another session, and not in ours: no outage explains
      // that (it restarted, or another PC took it over when this one fell silent).
      if (!link_ok() && Clock::now() - last_foreign_ < o_.lost_after)
        throw LinkError(transport_.describe(),
                        "the robot has not acknowledged command " + std::to_string(command_seq_) +
                            " for " + std::to_string(o_.give_up.count()) +
                            " ms and its frames belong to another session: it no longer knows "
                            "this one (did it restart, or did another PC take it over?); start "
                            "the mission again");
      robot::Outcome refused;
      refused.refused = true;
      return refused;
    }
  }
}

robot::SensorFrame LinkedRobot::sense() {
  // The robot sends a frame right after a motion's status and then every few tens of ms: wait
  // for a new one (sent after the last motion), or, when none comes, give the last one back.
  const auto end = Clock::now() + o_.fresh_frame;
  const std::uint64_t want = std::max(wanted_, returned_ + 1);
  pump(std::chrono::milliseconds(0));
  while (frames_ < want && Clock::now() < end) {
    heartbeat_if_due();
    pump(std::chrono::milliseconds(5));
  }
  if (frames_ < want) ++stats_.stale_frames;
  returned_ = frames_;
  heartbeat_if_due();
  return latest_;
}

}  // namespace pfnav::link
