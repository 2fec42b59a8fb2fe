#pragma once
// A barrier for a few threads that wait for microseconds at a time: the waiting threads spin
// (then yield), because putting a thread to sleep and waking it, as std::barrier does through a
// futex, costs tens of microseconds on a virtual machine (the idle vCPU halts and must be woken
// through the host), and the parallel explorer crosses a barrier five times a round. The last
// thread to arrive runs the completion before the others go on.

#include <atomic>
#include <cstdint>
#include <thread>

namespace pfnav::petri::detail {

template <typename Completion>
class SpinBarrier {
 public:
  SpinBarrier(unsigned threads, Completion completion)
      : threads_(threads), completion_(completion) {}

  void arrive_and_wait() {
    const auto phase = phase_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
      completion_();
      arrived_.store(0, std::memory_order_relaxed);
      phase_.store(phase + 1, std::memory_order_release);
      return;
    }
    for (unsigned spins = 0; phase_.load(std::memory_order_acquire) == phase; ++spins) {
      if (spins < kSpinsBeforeYield)
        __builtin_ia32_pause();
      else
        std::this_thread::yield();  // more threads than cores: let the others run
    }
  }

 private:
  static constexpr unsigned kSpinsBeforeYield = 1u << 14;  // tens of microseconds
  const unsigned threads_;
  Completion completion_;
  alignas(64) std::atomic<unsigned> arrived_{0};
  alignas(64) std::atomic<std::uint64_t> phase_{0};
};

}  // namespace pfnav::petri::detail
