// UDP: one datagram per send(); the robot answers the address it last heard from.
#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "transport_impl.hpp"

namespace pfnav::link {

namespace {

class UdpTransport final : public Transport {
 public:
  UdpTransport(const Uri& u, Role role) : role_(role) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(u.port);
    if (getaddrinfo(u.host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
      throw InputError(Diagnostic{"udp://" + u.host + ":" + std::to_string(u.port),
                                  {},
                                  "link",
                                  "cannot resolve '" + u.host + "'",
                                  {}});
    std::memcpy(&peer_, found->ai_addr, sizeof peer_);
    freeaddrinfo(found);
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "udp: socket");
    if (role == Role::kRobot) {
      const int yes = 1;
      ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      if (::bind(fd_, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_) != 0) {
        const int e = errno;
        ::close(fd_);
        throw InputError(Diagnostic{"udp://" + u.host + ":" + port,
                                    {},
                                    "link",
                                    "cannot listen there: " + std::generic_category().message(e),
                                    {}});
      }
      have_peer_ = false;  // until the PC speaks
    } else {
      have_peer_ = true;
    }
    name_ = "udp://" + u.host + ":" + port;
  }
  ~UdpTransport() override { ::close(fd_); }
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  void send(std::span<const std::uint8_t> bytes) override {
    if (!have_peer_ || bytes.empty()) return;
    // A full socket buffer or an unreachable peer loses the datagram, like a radio would.
    (void)::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                   reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  }

  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return 0;
    sockaddr_in from{};
    socklen_t size = sizeof from;
    const auto n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT,
                              reinterpret_cast<sockaddr*>(&from), &size);
    if (n <= 0) return 0;
    if (role_ == Role::kRobot) {
      peer_ = from;
      have_peer_ = true;
    }
    return static_cast<std::size_t>(n);
  }

  std::string describe() const override { return name_; }

 private:
  Role role_;
  int fd_ = -1;
  sockaddr_in peer_{};
  bool have_peer_ = false;
  std::string name_;
};

}  // namespace

std::unique_ptr<Transport> open_udp(const Uri& u, Role role) {
  return std::make_unique<UdpTransport>(u, role);
}

}  // namespace pfnav::link
