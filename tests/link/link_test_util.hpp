#pragma once
// Helpers for the link tests: a UDP robot end on a free port, a pseudo-terminal pair and a
// transport over a raw file descriptor (the master side of the pair, the PC's USB port).

#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <utility>

#include "pfnav/link/transport.hpp"

namespace pfnav::link::test {

inline std::pair<std::unique_ptr<Transport>, int> bind_udp_robot() {
  // Ports by process id, so that parallel test processes do not collide; the next on failure.
  for (int k = 0; k < 200; ++k) {
    const int port = 20000 + (static_cast<int>(::getpid()) * 7 + k) % 30000;
    try {
      return {open_transport("udp://127.0.0.1:" + std::to_string(port), Role::kRobot), port};
    } catch (const std::exception&) {  // in use: the next one
    }
  }
  throw std::runtime_error("no free UDP port");
}

struct Pty {
  int master = -1, slave = -1;
  std::string slave_path;
  Pty() {
    char name[128];
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
      throw std::runtime_error("openpty failed");
    slave_path = name;
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
};

class FdTransport final : public Transport {
 public:
  explicit FdTransport(int fd) : fd_(fd) {}
  void send(std::span<const std::uint8_t> bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const auto n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n <= 0 && errno != EAGAIN && errno != EINTR) return;
      if (n > 0) done += static_cast<std::size_t>(n);
    }
  }
  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return 0;
    const auto n = ::read(fd_, buffer.data(), buffer.size());
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  std::string describe() const override { return "pty master"; }

 private:
  int fd_;
};

}  // namespace pfnav::link::test
