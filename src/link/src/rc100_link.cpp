#include "pfnav/link/rc100_link.hpp"

#include <algorithm>
#include <cmath>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {

namespace {

constexpr std::uint16_t kDone = 1u << 11;
constexpr double kSensorPeriodS = 0.038;

std::chrono::milliseconds scaled(double robot_seconds, double speed) {
  return std::chrono::milliseconds(
      std::max<long>(1, std::lround(robot_seconds * 1000 / std::max(speed, 1e-3))));
}

}  // namespace

std::uint16_t rc100_status_word(const robot::Outcome& o) {
  const auto quarters = static_cast<unsigned>(std::clamp(std::lround(o.duration_s * 4), 0L, 63L));
  return pfl_rc100_word(PFL_RC100_STATUS, static_cast<std::uint16_t>(kDone | (quarters << 5) |
                                                                     (outcome_flags(o) & 0x1Fu)));
}

robot::Outcome rc100_outcome(std::uint16_t word) {
  pfl_status s{};
  s.outcome = static_cast<std::uint8_t>(word & 0x1Fu);
  s.duration_ms = ((word >> 5) & 0x3Fu) * 250u;
  return from_wire(s);
}

Rc100Robot::Rc100Robot(Transport& transport, const robot::MotionTimes& motions, double speed,
                       std::chrono::milliseconds status_timeout)
    : transport_(transport),
      motions_(motions),
      speed_(std::max(speed, 1e-3)),
      status_timeout_(status_timeout),
      start_(Clock::now()),
      last_rx_(Clock::now() - std::chrono::hours(1)) {
  pfl_rc100_init(&decoder_);
}

void Rc100Robot::send_word(std::uint16_t w) {
  std::uint8_t p[PFL_RC100_SIZE];
  pfl_rc100_encode(w, p);
  transport_.send(p);
}

void Rc100Robot::pump(std::chrono::milliseconds wait) {
  std::array<std::uint8_t, 256> buffer;
  const auto n = transport_.receive(buffer, wait);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint16_t w;
    if (!pfl_rc100_push(&decoder_, buffer[i], &w)) continue;
    last_rx_ = Clock::now();
    const unsigned channel = w >> 12;
    if (channel == PFL_RC100_STATUS) {
      status_ = w;
      status_seen_ = true;
    } else if (channel >= PFL_RC100_IR_FRONT && channel <= PFL_RC100_CENTROID) {
      channel_[channel] = static_cast<std::uint16_t>(w & 0x0FFFu);
      ++sensor_words_;
    }
  }
}

bool Rc100Robot::connect(std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end && sensor_words_ < 5) pump(std::chrono::milliseconds(10));
  return sensor_words_ >= 5;
}

bool Rc100Robot::link_ok() const {
  return Clock::now() - last_rx_ < scaled(0.5, speed_);
}

double Rc100Robot::time_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count() * speed_;
}

robot::Outcome Rc100Robot::execute(const robot::Command& c) {
  const auto w = to_wire(c);
  const auto wait = std::chrono::duration<double>(
      robot::status_wait_s(motions_, c, std::chrono::duration<double>(status_timeout_).count()));
  status_seen_ = false;
  // Once, but for a pan (robot::repeatable): a resent walk might run twice. A pan is sent again
  // only while the sensor packets arrive (in an outage each send costs the wait).
  for (int k = 0; k < (robot::repeatable(c) ? robot::kRepeatTries : 1) && !status_seen_; ++k) {
    if (k > 0 && !link_ok()) break;
    send_word(pfl_rc100_command_word(&w));
    const auto end =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(wait / std::max(speed_, 1e-3));
    while (!status_seen_ && Clock::now() < end) pump(std::chrono::milliseconds(2));
  }
  if (!status_seen_) {
    robot::Outcome refused;
    refused.refused = true;
    return refused;
  }
  auto o = rc100_outcome(status_);
  pan_deg_ = robot::pan_after(pan_deg_, c, o);  // a lost pan may not have been made
  fallen_ = robot::down_after(fallen_, c, o);   // a refusal too: the fall's status may be lost
  // The Task program cannot measure the walk: assume the nominal one.
  if (const double nominal = robot::nominal_walk_m(motions_, c.motion); nominal > 0 && !o.refused)
    o.moved_m = nominal;
  if (o.bumped) o.moved_m /= 2;  // stopped part way: a guess
  return o;
}

robot::SensorFrame Rc100Robot::sense() {
  // A snapshot is five packets: wait for five new ones (one of each, if none was lost).
  const auto want = sensor_words_ + 5;
  const auto end = Clock::now() + scaled(0.25, speed_);
  while (sensor_words_ < want && Clock::now() < end) pump(std::chrono::milliseconds(2));
  robot::SensorFrame f;
  f.time_s = time_s();
  f.ir_adc = {channel_[PFL_RC100_IR_FRONT], channel_[PFL_RC100_IR_LEFT],
              channel_[PFL_RC100_IR_RIGHT]};
  f.pan_deg = pan_deg_;
  f.fallen = fallen_;
  if (channel_[PFL_RC100_PIXELS] > 0) {
    f.camera.count = 1;
    auto& r = f.camera.regions[0];
    r.color = 1;
    r.pixels = channel_[PFL_RC100_PIXELS];
    r.cx = channel_[PFL_RC100_CENTROID] / 16.0;
  }
  return f;
}

Rc100Emulator::Rc100Emulator(Transport& transport, robot::Body& body, double speed)
    : transport_(transport), body_(body), speed_(std::max(speed, 1e-3)) {
  pfl_rc100_init(&decoder_);
  next_sensors_ = Clock::now();
}

void Rc100Emulator::send_word(std::uint16_t w) {
  std::uint8_t p[PFL_RC100_SIZE];
  pfl_rc100_encode(w, p);
  transport_.send(p);
}

void Rc100Emulator::send_sensors() {
  const auto f = body_.sense();
  // The target's region: the largest of colour 1 (what a Task program would pick).
  std::uint16_t pixels = 0, cx16 = 0;
  for (int i = 0; i < f.camera.count; ++i) {
    const auto& r = f.camera.regions[static_cast<std::size_t>(i)];
    if (r.color == 1 && r.pixels > pixels) {
      pixels = std::min<std::uint16_t>(r.pixels, 4095);
      cx16 = static_cast<std::uint16_t>(std::lround(std::clamp(r.cx, 0.0, 159.9) * 16));
    }
  }
  send_word(pfl_rc100_word(PFL_RC100_IR_FRONT, f.ir_adc[0]));
  send_word(pfl_rc100_word(PFL_RC100_IR_LEFT, f.ir_adc[1]));
  send_word(pfl_rc100_word(PFL_RC100_IR_RIGHT, f.ir_adc[2]));
  send_word(pfl_rc100_word(PFL_RC100_PIXELS, pixels));
  send_word(pfl_rc100_word(PFL_RC100_CENTROID, cx16));
  next_sensors_ = Clock::now() + scaled(kSensorPeriodS, speed_);
}

void Rc100Emulator::serve(const std::atomic<bool>& stop) {
  std::array<std::uint8_t, 256> buffer;
  while (!stop.load(std::memory_order_relaxed)) {
    const auto n = transport_.receive(buffer, std::chrono::milliseconds(2));
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t w;
      pfl_command c;
      if (!pfl_rc100_push(&decoder_, buffer[i], &w) || !pfl_rc100_parse_command(w, &c)) continue;
      if (running_) continue;  // the Task program is busy with a motion: the packet is lost
      ++commands_;
      outcome_ = body_.execute(*from_wire(c));
      running_ = true;
      motion_end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(outcome_.duration_s / speed_));
    }
    if (running_ && Clock::now() >= motion_end_) {
      running_ = false;
      send_word(rc100_status_word(outcome_));
      send_sensors();
    }
    if (Clock::now() >= next_sensors_) send_sensors();
  }
}

}  // namespace pfnav::link
