#include "rc100_channel.hpp"

#include <algorithm>
#include <limits>

namespace pfnav::supervisor {

namespace {
// The PC takes the link as down when nothing arrived for this long (Rc100Robot::link_ok).
constexpr double kLinkQuietS = 0.5;
// sense() waits this long for a fresh snapshot before it keeps the old values.
constexpr double kSnapshotWaitS = 0.25;
}  // namespace

Rc100Channel::Rc100Channel(robot::Body& body, const SimulatedLink& link, std::uint64_t seed)
    : body_(body), link_(link), rng_(seed ^ 0x7263313030ULL) {
  next_outage_s_ = link_.outage_every_s > 0 && link_.outage_s > 0
                       ? std::exponential_distribution<double>(1 / link_.outage_every_s)(rng_)
                       : std::numeric_limits<double>::infinity();
}

bool Rc100Channel::in_outage() {
  const double now = body_.time_s();
  while (now >= next_outage_s_) {  // outages that began (and perhaps ended) since the last packet
    ++outages_;
    outage_end_s_ = next_outage_s_ + link_.outage_s;
    next_outage_s_ =
        outage_end_s_ + std::exponential_distribution<double>(1 / link_.outage_every_s)(rng_);
  }
  return now < outage_end_s_;
}

bool Rc100Channel::lost() {
  ++packets_;
  const bool gone =
      in_outage() || std::bernoulli_distribution(std::clamp(link_.loss, 0.0, 1.0))(rng_);
  if (gone)
    ++lost_;
  else
    last_rx_s_ = body_.time_s();
  return gone;
}

bool Rc100Channel::link_ok() const {
  return last_rx_s_ >= 0 && body_.time_s() - last_rx_s_ < kLinkQuietS;
}

std::optional<robot::Outcome> Rc100Channel::send_once(const robot::Command& c) {
  const double sent = body_.time_s();
  const double wait = robot::status_wait_s(body_.params().motion, c, link_.status_timeout_s);
  if (lost()) {  // the robot never heard it
    ++commands_lost_;
    body_.wait(wait);
    return std::nullopt;
  }
  auto o = body_.execute(c);
  if (lost()) {  // it ran, but the PC does not know
    ++statuses_lost_;
    body_.wait(std::max(0.0, sent + wait - body_.time_s()));
    return std::nullopt;
  }
  return o;
}

robot::Outcome Rc100Channel::execute(const robot::Command& c) {
  std::optional<robot::Outcome> status;
  // Sent again only while the sensor stream flows: in an outage every send is lost, and each
  // costs the wait.
  for (int k = 0; k < (robot::repeatable(c) ? robot::kRepeatTries : 1) && !status; ++k) {
    if (k > 0 && in_outage()) break;
    status = send_once(c);
  }
  if (!status) {
    robot::Outcome refused;
    refused.refused = true;
    return refused;
  }
  auto o = *status;
  pan_deg_ = robot::pan_after(pan_deg_, c, o);
  fallen_ = robot::down_after(fallen_, c, o);  // a refusal too: the fall's status may be lost
  // The Task program cannot measure a walk: the nominal length.
  if (const double nominal = robot::nominal_walk_m(body_.params().motion, c.motion);
      nominal > 0 && !o.refused)
    o.moved_m = nominal;
  if (o.bumped) o.moved_m /= 2;  // stopped part way: Rc100Robot's guess
  o.steps = 0;                   // not in the status packet
  return o;
}

// The robot streams its sensors as five packets every 38 ms: a packet lost outside an outage is
// replaced by the next within the 0.25 s the PC waits, so only an outage leaves the PC with the
// values it last got (and the wait).
robot::SensorFrame Rc100Channel::sense() {
  const auto fresh = body_.sense();
  if (!have_frame_ || !in_outage()) {
    packets_ += 5;
    last_rx_s_ = body_.time_s();
    last_ = fresh;
    have_frame_ = true;
  } else {
    lost_ += 5;
    packets_ += 5;
    body_.wait(kSnapshotWaitS);
  }
  auto f = last_;
  f.time_s = body_.time_s();
  f.pan_deg = pan_deg_;
  f.fallen = fallen_;
  return f;
}

std::vector<std::pair<std::string, double>> Rc100Channel::link_statistics() const {
  return {{"packets", static_cast<double>(packets_)},
          {"lost", static_cast<double>(lost_)},
          {"outages", static_cast<double>(outages_)},
          {"commands_lost", static_cast<double>(commands_lost_)},
          {"statuses_lost", static_cast<double>(statuses_lost_)}};
}

}  // namespace pfnav::supervisor
