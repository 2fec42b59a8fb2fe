// UDP: one datagram per send(). The PC's socket is connected to the robot's address, so the
// kernel drops datagrams from anyone else. The robot's end hears everyone, but answers only the
// peer its session is pinned to (pin_peer, on a new session) and tells the session layer which
// datagrams came from elsewhere (from_peer), so that a spoofing sender steers nothing.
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

bool same_address(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_family == b.sin_family && a.sin_port == b.sin_port &&
         a.sin_addr.s_addr == b.sin_addr.s_addr;
}

class UdpTransport final : public Transport {
 public:
  UdpTransport(const Uri& u, Role role) : role_(role) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(u.port);
    name_ = "udp://" + u.host + ":" + port;
    if (getaddrinfo(u.host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
      throw InputError(Diagnostic{name_, {}, "link", "cannot resolve '" + u.host + "'", {}});
    sockaddr_in address{};
    std::memcpy(&address, found->ai_addr, sizeof address);
    freeaddrinfo(found);
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "udp: socket");
    const auto* sa = reinterpret_cast<const sockaddr*>(&address);
    if (role == Role::kRobot) {
      const int yes = 1;
      ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      if (::bind(fd_, sa, sizeof address) != 0) fail("cannot listen there");
    } else {
      // Connected: send() goes to the robot, and only the robot's datagrams are received.
      if (::connect(fd_, sa, sizeof address) != 0) fail("cannot reach it");
      peer_ = address;
      have_peer_ = true;
    }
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
    last_from_ = from;
    from_peer_ = !have_peer_ || same_address(from, peer_);
    if (role_ == Role::kPc && !from_peer_) return 0;  // not the robot (cannot pass a connect)
    return static_cast<std::size_t>(n);
  }

  bool from_peer() const override { return from_peer_; }

  void pin_peer() override {
    if (role_ != Role::kRobot) return;
    peer_ = last_from_;
    have_peer_ = true;
    from_peer_ = true;
  }

  std::string describe() const override { return name_; }

  std::string peer() const override {
    if (!have_peer_) return {};
    char host[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &peer_.sin_addr, host, sizeof host);
    return std::string(host) + ":" + std::to_string(ntohs(peer_.sin_port));
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const int e = errno;
    ::close(fd_);
    throw InputError(
        Diagnostic{name_, {}, "link", what + ": " + std::generic_category().message(e), {}});
  }

  Role role_;
  int fd_ = -1;
  sockaddr_in peer_{}, last_from_{};
  bool have_peer_ = false, from_peer_ = true;
  std::string name_;
};

}  // namespace

std::unique_ptr<Transport> open_udp(const Uri& u, Role role) {
  return std::make_unique<UdpTransport>(u, role);
}

}  // namespace pfnav::link
