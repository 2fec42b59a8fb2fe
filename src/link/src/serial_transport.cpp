// Serial: termios raw 8N1 at the URI's baud rate, non-blocking, poll() for input.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "transport_impl.hpp"

namespace pfnav::link {

namespace {

speed_t speed_of(int baud, const std::string& uri) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    default:
      throw InputError(Diagnostic{uri,
                                  {},
                                  "link",
                                  "unsupported baud rate " + std::to_string(baud) +
                                      " (9600 ... 1000000; the ZIG2Serial uses 57600)",
                                  {}});
  }
}

class SerialTransport final : public Transport {
  [[noreturn]] void refuse(int error, const std::string& what) const {
    throw InputError(
        Diagnostic{name_, {}, "link", what + ": " + std::generic_category().message(error), {}});
  }

 public:
  explicit SerialTransport(const Uri& u) : name_("serial://" + u.path) {
    const speed_t speed = speed_of(u.baud, name_);
    fd_ = ::open(u.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) refuse(errno, "cannot open " + u.path);
    termios t{};
    if (::tcgetattr(fd_, &t) != 0) {
      const int e = errno;
      ::close(fd_);
      refuse(e, u.path + " is no serial port");
    }
    ::cfmakeraw(&t);
    t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
    t.c_cflag |= CLOCAL | CREAD | CS8;
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    ::cfsetispeed(&t, speed);
    ::cfsetospeed(&t, speed);
    if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
      const int e = errno;
      ::close(fd_);
      refuse(e, "cannot configure " + u.path);
    }
    name_ += "?baud=" + std::to_string(u.baud);
  }
  ~SerialTransport() override { ::close(fd_); }
  SerialTransport(const SerialTransport&) = delete;
  SerialTransport& operator=(const SerialTransport&) = delete;

  void send(std::span<const std::uint8_t> bytes) override {
    std::size_t done = 0;
    // Non-blocking: wait for room a little, then give up on the rest (the protocol retransmits).
    for (int tries = 0; done < bytes.size() && tries < 50; ++tries) {
      const auto n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno != EAGAIN && errno != EINTR) return;
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 2);
    }
  }

  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return 0;
    const auto n = ::read(fd_, buffer.data(), buffer.size());
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }

  std::string describe() const override { return name_; }

 private:
  int fd_ = -1;
  std::string name_;
};

}  // namespace

std::unique_ptr<Transport> open_serial(const Uri& u) {
  return std::make_unique<SerialTransport>(u);
}

}  // namespace pfnav::link
