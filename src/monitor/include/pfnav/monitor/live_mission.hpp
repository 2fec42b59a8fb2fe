#pragma once
// A mission run live for the monitor: a thread steps it (paced to `speed` times real time),
// and the controls start, pause, single-step, reset it, fire an enabled transition by hand or
// inject a fault. Every cycle is published as one JSON object; readers take the newest one and
// never hold the control loop up (a reader that falls behind skips cycles).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "pfnav/simulation/simulation.hpp"

namespace pfnav::monitor {

struct Published {
  std::uint64_t sequence = 0;                // 1, 2, ... per published cycle
  std::shared_ptr<const std::string> json;   // the cycle's state (the run log line's keys)
  std::chrono::steady_clock::time_point at;  // when it was published (latency measurements)
};

// A world as the monitor API gives it (GET /api/world).
std::string world_json(const world::World& w);
// The dashboard's view of a FIS (/api/fis; LiveMission::fis_json).
std::string fis_json(const fuzzy::Engine& e);

class LiveMission {
 public:
  explicit LiveMission(supervisor::RunOptions options, double speed = 1);
  ~LiveMission();
  LiveMission(const LiveMission&) = delete;
  LiveMission& operator=(const LiveMission&) = delete;

  void start();
  void pause();
  // One cycle now (paused or not); false once the mission has ended.
  bool step();
  // A fresh run; `world` empty keeps the current one. InputError for a bad world.
  void reset(const std::string& world = "");
  // false when the transition is not enabled; InputError when the net has no such transition.
  bool fire(const std::string& transition);
  void set_speed(double speed);
  // Runs the control loop on that CPU only (keeping its caches its own while the server's
  // threads run on the others); false when the system refuses (e.g. no such CPU).
  bool pin_loop_to_cpu(int cpu);
  void inject_fault(const std::string& fault);  // InputError for an unknown one

  bool running() const { return running_.load(); }
  // The control loop's own work: cycles stepped and the wall time they took (what readers
  // must not slow down).
  struct LoopStats {
    std::uint64_t cycles = 0;
    double step_seconds = 0;      // wall time
    double step_cpu_seconds = 0;  // the loop thread's CPU time
    double late_seconds = 0;      // how much later than due the cycles started (the pacing)
  };
  LoopStats loop_stats() const;
  double speed() const { return speed_.load(); }
  // The newest published cycle, at once.
  Published latest() const;
  // Waits until a cycle newer than `after` is published (or the timeout); the newest one.
  Published wait_newer(std::uint64_t after, std::chrono::milliseconds timeout) const;
  // The net, the run's summary so far, the world: for /api/net and /api/state.
  std::string net_json() const;
  std::string summary_json() const;
  std::string world_name() const;
  // The mission's FIS for the dashboard (docs/monitor.md, /api/fis): its variables with each
  // term's membership sampled over the range, its rules' text in the order of the log's
  // `fis.rules`, and control surfaces of each output over the first two inputs at five values
  // of the third.
  std::string fis_json() const;
  // The robot's map now (MissionRun::map_json): "null" without one.
  std::string map_json() const;
  // The arena: {"name", "width", "height", "obstacles": [[[x, y], ...]], "target", "start"}.
  std::string world_json() const;

 private:
  void loop();
  // Publishes the current state now (run_mutex_ held): the controls, whose callers read it next.
  void publish_locked();
  void publish_locked(std::chrono::steady_clock::time_point cycle_end);
  // The control loop's publication: the fan-out thread serialises the state, off the loop.
  void request_publish(std::chrono::steady_clock::time_point cycle_end);
  void notify_readers();
  void fan_out();

  supervisor::RunOptions options_;
  std::atomic<double> speed_;
  std::atomic<bool> running_{false}, quit_{false};
  mutable std::mutex run_mutex_;  // guards run_ (the control loop and the controls)
  std::unique_ptr<supervisor::MissionRun> run_;
  mutable std::mutex publish_mutex_;
  mutable std::condition_variable published_;
  Published latest_;
  LoopStats loop_stats_;          // guarded by run_mutex_
  std::condition_variable wake_;  // the loop sleeps on it while paused
  std::mutex wake_mutex_;
  // Serialising a cycle's state and waking every reader (a system call each) is done by a
  // thread of its own, so that the control loop's cost is its control work only, whatever
  // the number of readers (it wakes one thread).
  std::mutex fan_out_mutex_;
  std::condition_variable fan_out_;
  bool fan_out_pending_ = false;    // wake the readers
  bool fan_out_serialize_ = false;  // and first publish the loop's newest cycle
  std::chrono::steady_clock::time_point fan_out_cycle_end_;
  std::thread fan_out_thread_;
  std::thread thread_;
};

}  // namespace pfnav::monitor
