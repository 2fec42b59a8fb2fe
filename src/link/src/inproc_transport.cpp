// In process: two byte queues between two ends, a mutex and a condition variable each.
#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "transport_impl.hpp"

namespace pfnav::link {

namespace {

struct Queue {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::uint8_t> bytes;
};

class InprocEnd final : public Transport {
 public:
  InprocEnd(std::shared_ptr<Queue> in, std::shared_ptr<Queue> out, const char* name)
      : in_(std::move(in)), out_(std::move(out)), name_(name) {}

  void send(std::span<const std::uint8_t> bytes) override {
    {
      std::lock_guard lock(out_->mutex);
      out_->bytes.insert(out_->bytes.end(), bytes.begin(), bytes.end());
    }
    out_->ready.notify_one();
  }

  std::size_t receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    std::unique_lock lock(in_->mutex);
    if (!in_->ready.wait_for(lock, timeout, [&] { return !in_->bytes.empty(); })) return 0;
    const std::size_t n = std::min(buffer.size(), in_->bytes.size());
    std::copy_n(in_->bytes.begin(), n, buffer.begin());
    in_->bytes.erase(in_->bytes.begin(), in_->bytes.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }

  std::string describe() const override { return name_; }

 private:
  std::shared_ptr<Queue> in_, out_;
  const char* name_;
};

}  // namespace

std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> make_inproc_pair() {
  auto a = std::make_shared<Queue>(), b = std::make_shared<Queue>();
  return {std::make_unique<InprocEnd>(a, b, "inproc (PC)"),
          std::make_unique<InprocEnd>(b, a, "inproc (robot)")};
}

std::unique_ptr<Transport> open_transport(const std::string& uri, Role role) {
  const Uri u = parse_uri(uri);
  if (u.scheme == "udp") return open_udp(u, role);
  if (u.scheme == "serial") return open_serial(u);
  throw InputError(Diagnostic{uri,
                              {},
                              "link",
                              "an in-process link has two ends in one program: "
                              "use `pfnav run --link inproc`, which starts the emulator too",
                              {}});
}

}  // namespace pfnav::link
