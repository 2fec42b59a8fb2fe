#pragma once
// Byte transports the link runs over, chosen by URI (docs/protocol.md):
//   udp://HOST:PORT                 the robot binds HOST:PORT, the PC sends there; one frame
//                                   per datagram, the robot answers whoever spoke last
//   serial:///dev/ttyUSB0?baud=57600  termios, raw 8N1, non-blocking (the ZIG2Serial rate)
// and an in-process pair for tests and `--link inproc`. Transports move bytes only; framing,
// CRC and retransmission are the protocol's.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>

namespace pfnav::link {

class Transport {
 public:
  virtual ~Transport() = default;
  // Best effort: a transport may lose what it cannot deliver (as a radio does).
  virtual void send(std::span<const std::uint8_t> bytes) = 0;
  // Waits up to `timeout` for bytes; returns how many were read into `buffer` (0: none came).
  virtual std::size_t receive(std::span<std::uint8_t> buffer,
                              std::chrono::milliseconds timeout) = 0;
  virtual std::string describe() const = 0;
};

enum class Role { kPc, kRobot };  // the PC connects, the robot listens

// Throws InputError naming the URI for a malformed one, std::system_error when the OS refuses.
std::unique_ptr<Transport> open_transport(const std::string& uri, Role role);

// Two ends of an in-process byte pipe (thread-safe).
std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> make_inproc_pair();

struct Uri {
  std::string scheme, host, path;
  int port = 0;
  int baud = 57600;
};
Uri parse_uri(const std::string& uri);  // InputError on anything it does not understand

}  // namespace pfnav::link
