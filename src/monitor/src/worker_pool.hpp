#pragma once
// The server's workers: a pool that grows when every worker is busy (up to `max` threads), so
// that clients holding connections — event streams, slow or stalled senders — never take the
// last worker from the API. httplib's own pool has a fixed size: 32 slow connections stopped
// /api/state and /api/control (issue 15, #7).

#include <httplib.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pfnav::monitor {

class GrowingPool final : public httplib::TaskQueue {
 public:
  GrowingPool(std::size_t initial, std::size_t max) : max_(max) {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < initial; ++i) spawn_locked();
  }
  ~GrowingPool() override { shutdown(); }
  GrowingPool(const GrowingPool&) = delete;
  GrowingPool& operator=(const GrowingPool&) = delete;

  void enqueue(std::function<void()> task) override {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    tasks_.push_back(std::move(task));
    if (idle_ < tasks_.size() && threads_.size() < max_) spawn_locked();
    wake_.notify_one();
  }

  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void spawn_locked() {
    threads_.emplace_back([this] {
      std::unique_lock lock(mutex_);
      for (;;) {
        ++idle_;
        wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
        --idle_;
        if (tasks_.empty()) return;  // stopping, and nothing left to do
        auto task = std::move(tasks_.front());
        tasks_.pop_front();
        lock.unlock();
        task();
        lock.lock();
      }
    });
  }

  std::size_t max_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

}  // namespace pfnav::monitor
