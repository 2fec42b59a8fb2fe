#pragma once
// A barrier for a few threads that wait for microseconds at a time: a waiting thread spins a
// little before it sleeps, because putting a thread to sleep and waking it, as std::barrier does
// at once, costs tens of microseconds on a virtual machine (the idle vCPU halts and must be
// woken through the host), and the parallel explorer crosses a barrier five times a round. It
// does sleep after that (a futex, std::atomic::wait): with more threads than free cores — ctest
// running tests side by side — a spinning thread would take the core from the one it waits
// for. The last thread to arrive runs the completion before the others go on.

#include <atomic>
#include <cstdint>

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
      phase_.notify_all();
      return;
    }
    for (unsigned spins = 0; spins < kSpinsBeforeSleep; ++spins) {
      if (phase_.load(std::memory_order_acquire) != phase) return;
      relax();
    }
    for (auto now = phase; now == phase; now = phase_.load(std::memory_order_acquire))
      phase_.wait(phase, std::memory_order_acquire);
  }

 private:
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();  // the spinning thread yields the core's pipeline to its sibling
#endif
  }
  static constexpr unsigned kSpinsBeforeSleep = 1u << 13;  // a few hundred microseconds
  const unsigned threads_;
  Completion completion_;
  alignas(64) std::atomic<unsigned> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> phase_{0};  // 32 bits: a futex word
};

}  // namespace pfnav::petri::detail
