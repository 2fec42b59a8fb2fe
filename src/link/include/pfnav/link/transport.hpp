#pragma once
// Byte transports the link runs over, chosen by URI (docs/protocol.md):
//   udp://HOST:PORT                 the robot binds HOST:PORT, the PC sends there; one frame
//                                   per datagram; the robot answers the PC its session is pinned
//                                   to, the PC hears only the robot's address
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
  // Whether the bytes of the last receive() came from the peer this end is pinned to. Only a
  // UDP robot end can hear several senders; before it is pinned, everything is "from the peer".
  virtual bool from_peer() const { return true; }
  // Pins the peer to the sender of the last receive(): a new session's PC; from now on replies
  // go there only.
  virtual void pin_peer() {}
  // Who the peer is ("127.0.0.1:40312"), when the transport has addresses; else empty.
  virtual std::string peer() const { return {}; }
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
