#include <atomic>
#include <csignal>

#include "mission_options.hpp"

namespace pfnav::cli {

namespace {
// A signal handler may only touch a lock-free atomic: the one global the program has.
std::atomic<bool> g_interrupted{false};  // NOLINT
extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
}
}  // namespace

bool interrupted() {
  static const bool installed = [] {
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    return true;
  }();
  (void)installed;
  return g_interrupted.load();
}

}  // namespace pfnav::cli
