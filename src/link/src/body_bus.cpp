#include "pfnav/link/body_bus.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>

#include "pfnav/link/wire.hpp"

namespace pfnav::link {
namespace {

// The bytes the master may write: the motion, its angle, the control byte, the firmware's
// report. Everything else is the device's.
bool writable(std::size_t address, std::size_t count) {
  const std::size_t end = address + count;
  const bool motion = address >= BODY_MOTION && end <= BODY_CONTROL + 1;
  const bool report = address >= BODY_FIRMWARE_STATS && end <= BODY_TABLE_SIZE;
  return count > 0 && (motion || report);
}

}  // namespace

BodyBusServer::BodyBusServer(Transport& transport, robot::Body& body, int speed, std::ostream* log)
    : transport_(transport), body_(body), speed_(std::clamp(speed, 1, 1000)), log_(log) {
  dxl_decoder_init(&decoder_);
  dxl_put16(&table_[BODY_MODEL_NUMBER], BODY_MODEL);
  table_[BODY_FIRMWARE] = BODY_VERSION;
  dxl_put16(&table_[BODY_SPEED], static_cast<std::uint16_t>(speed_));
}

void BodyBusServer::note(const char* what) {
  if (log_ == nullptr) return;
  // Wall-clock time (epoch seconds): a test compares it with when it stopped the PC.
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const double seconds = std::chrono::duration<double>(now).count();
  *log_ << "pfnav robot: [" << std::fixed << std::setprecision(3) << seconds << "] " << what
        << " (body time " << std::setprecision(2) << body_.time_s() << " s)\n"
        << std::flush;
}

void BodyBusServer::refresh_state() {
  if (running_ && Clock::now() >= motion_end_) running_ = false;
  table_[BODY_STATE] = running_ ? PFL_RUNNING : (stats_.motions > 0 ? PFL_DONE : 0);
}

void BodyBusServer::control(std::uint8_t code) {
  if (code == BODY_GO) {
    pfl_command c{};
    c.motion = table_[BODY_MOTION];
    c.angle_cdeg = static_cast<std::int16_t>(dxl_get16(&table_[BODY_ANGLE]));
    const auto command = from_wire(c);
    outcome_ = command ? body_.execute(*command) : robot::Outcome{.refused = true};
    ++stats_.motions;
    running_ = true;
    motion_end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(outcome_.duration_s / speed_));
    table_[BODY_STARTS] = static_cast<std::uint8_t>(table_[BODY_STARTS] + 1);
    dxl_put32(&table_[BODY_DURATION],
              static_cast<std::uint32_t>(std::lround(outcome_.duration_s * 1000)));
    dxl_put16(
        &table_[BODY_MOVED],
        static_cast<std::uint16_t>(std::lround(std::clamp(outcome_.moved_m, 0.0, 60.0) * 1000)));
    table_[BODY_STEPS] = static_cast<std::uint8_t>(std::clamp(outcome_.steps, 0, 255));
    table_[BODY_OUTCOME] = outcome_flags(outcome_);
    return;
  }
  const bool moving = running_;
  if (running_) table_[BODY_OUTCOME] |= PFL_OUT_ABORTED;
  running_ = false;
  if (code == BODY_STOP_SESSION) {
    body_.reset();
    ++stats_.sessions;
    note(moving ? "a new session: the body stopped mid-motion and is back at the start"
                : "a new session: the body is back at the start");
  } else {
    ++stats_.watchdog_stops;
    note(moving ? "the firmware's watchdog stopped the body mid-motion"
                : "the firmware's watchdog stopped the body (it was standing)");
  }
}

bool BodyBusServer::read(std::size_t address, std::size_t count, std::uint8_t* out) {
  if (count == 0 || count > DXL_MAX_PARAMS || address + count > BODY_TABLE_SIZE) return false;
  refresh_state();
  if (address < BODY_SENSORS + BODY_SENSORS_SIZE && address + count > BODY_SENSORS) {
    const auto sensors = to_wire(body_.sense());  // sensing now
    body_pack_sensors(&sensors, &table_[BODY_SENSORS]);
  }
  std::memcpy(out, &table_[address], count);
  return true;
}

bool BodyBusServer::write(std::size_t address, const std::uint8_t* data, std::size_t count) {
  if (!writable(address, count)) return false;
  const bool controls = address <= BODY_CONTROL && address + count > BODY_CONTROL;
  const std::uint8_t code = controls ? data[BODY_CONTROL - address] : 0;
  if (controls && (code < BODY_GO || code > BODY_STOP_SESSION)) return false;  // nothing written
  std::memcpy(&table_[address], data, count);
  if (address + count > BODY_FIRMWARE_STATS) {
    stats_.firmware_reported = true;
    for (std::size_t i = 0; i < stats_.firmware.size(); ++i)
      stats_.firmware[i] = dxl_get32(&table_[BODY_FIRMWARE_STATS + 4 * i]);
  }
  if (controls) {
    table_[BODY_CONTROL] = 0;  // write-only: reads as 0
    control(code);
  }
  return true;
}

void BodyBusServer::answer(std::uint8_t error, const std::uint8_t* data, std::size_t count) {
  dxl_packet p{};
  p.id = BODY_ID;
  p.code = error;
  p.count = static_cast<std::uint8_t>(std::min<std::size_t>(count, DXL_MAX_PARAMS));
  if (count > 0) std::memcpy(p.params, data, p.count);
  std::array<std::uint8_t, DXL_MAX_PACKET> bytes{};
  const std::size_t n = dxl_encode(&p, bytes.data(), bytes.size());
  transport_.send({bytes.data(), n});
}

void BodyBusServer::handle(const dxl_packet& p) {
  ++stats_.packets;
  if (p.id != BODY_ID) {  // a servo's packet on a shared bus: not ours to answer
    ++stats_.other_ids;
    return;
  }
  std::array<std::uint8_t, DXL_MAX_PARAMS> data{};
  switch (p.code) {
    case DXL_PING:
      answer(0, nullptr, 0);
      return;
    case DXL_READ:
      if (p.count == 2 && read(p.params[0], p.params[1], data.data())) {
        answer(0, data.data(), p.params[1]);
        return;
      }
      break;
    case DXL_WRITE:
      if (p.count >= 2 && write(p.params[0], p.params + 1, p.count - 1u)) {
        answer(0, nullptr, 0);
        return;
      }
      break;
    default:
      ++stats_.errors;
      answer(DXL_ERR_INSTRUCTION, nullptr, 0);
      return;
  }
  ++stats_.errors;
  answer(DXL_ERR_RANGE, nullptr, 0);
}

void BodyBusServer::serve(const std::atomic<bool>& stop) {
  std::array<std::uint8_t, 512> buffer;
  while (!stop.load(std::memory_order_relaxed)) {
    const std::size_t n = transport_.receive(buffer, std::chrono::milliseconds(5));
    for (std::size_t i = 0; i < n; ++i) {
      dxl_packet p;
      if (dxl_decoder_push(&decoder_, buffer[i], &p)) handle(p);
    }
  }
  stats_.checksum_errors = decoder_.stats.checksum_errors;
  stats_.dropped_bytes = decoder_.stats.dropped_bytes;
}

}  // namespace pfnav::link
