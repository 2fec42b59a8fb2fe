#include "pfnav/monitor/live_mission.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <utility>

#include <nlohmann/json.hpp>

#include "pfnav/supervisor/supervisor.hpp"

namespace pfnav::monitor {

namespace {
// The calling thread's CPU time: the loop's own work, whatever else the machine runs.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}
}  // namespace

LiveMission::LiveMission(supervisor::RunOptions options, double speed)
    : options_(std::move(options)),
      speed_(speed),
      run_(std::make_unique<supervisor::MissionRun>(options_)) {
  fan_out_thread_ = std::thread([this] { fan_out(); });
  std::lock_guard lock(run_mutex_);
  publish_locked();
  thread_ = std::thread([this] { loop(); });
}

LiveMission::~LiveMission() {
  quit_.store(true);
  wake_.notify_all();
  thread_.join();
  notify_readers();
  fan_out_thread_.join();
}

void LiveMission::fan_out() {
  for (;;) {
    bool serialize = false;
    std::chrono::steady_clock::time_point cycle_end;
    {
      std::unique_lock lock(fan_out_mutex_);
      fan_out_.wait(lock, [&] { return fan_out_pending_; });
      fan_out_pending_ = false;
      serialize = std::exchange(fan_out_serialize_, false);
      cycle_end = fan_out_cycle_end_;
    }
    if (serialize && !quit_.load()) {
      std::lock_guard lock(run_mutex_);
      publish_locked(cycle_end);
    }
    published_.notify_all();
    if (quit_.load()) return;
  }
}

void LiveMission::publish_locked() {
  publish_locked(std::chrono::steady_clock::now());
  notify_readers();
}

void LiveMission::publish_locked(std::chrono::steady_clock::time_point cycle_end) {
  auto json = std::make_shared<const std::string>(run_->state_json());
  std::lock_guard lock(publish_mutex_);
  latest_ = {latest_.sequence + 1, std::move(json), cycle_end};
}

void LiveMission::notify_readers() {
  {
    std::lock_guard lock(fan_out_mutex_);
    fan_out_pending_ = true;
  }
  fan_out_.notify_one();
}

void LiveMission::request_publish(std::chrono::steady_clock::time_point cycle_end) {
  {
    std::lock_guard lock(fan_out_mutex_);
    fan_out_pending_ = true;
    fan_out_serialize_ = true;
    fan_out_cycle_end_ = cycle_end;
  }
  fan_out_.notify_one();
}

void LiveMission::loop() {
  using Clock = std::chrono::steady_clock;
  double sim_start = 0;
  auto wall_start = Clock::now();
  bool was_running = false;
  Clock::time_point due;  // when the next cycle should start
  while (!quit_.load()) {
    if (!running_.load()) {
      std::unique_lock lock(wake_mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(50));
      was_running = false;
      continue;
    }
    double sim_now = 0;
    Clock::time_point cycle_end;
    {
      std::lock_guard lock(run_mutex_);
      if (!was_running) {  // (re)started: pace from here
        sim_start = run_->time_s();
        wall_start = Clock::now();
        was_running = true;
        due = wall_start;
      }
      const auto t0 = Clock::now();
      loop_stats_.late_seconds += std::max(0.0, std::chrono::duration<double>(t0 - due).count());
      const double cpu0 = thread_cpu_seconds();
      if (!run_->step()) running_.store(false);
      cycle_end = Clock::now();
      ++loop_stats_.cycles;
      loop_stats_.step_seconds += std::chrono::duration<double>(cycle_end - t0).count();
      loop_stats_.step_cpu_seconds += thread_cpu_seconds() - cpu0;
      sim_now = run_->time_s();
    }
    request_publish(cycle_end);
    // Pace: the simulated time may run `speed` times faster than the wall clock, and at most
    // 200 cycles per second go out (a cycle that takes no simulated time still takes 5 ms).
    const auto paced =
        wall_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                         (sim_now - sim_start) / std::max(speed_.load(), 1e-3)));
    due = std::max(paced, Clock::now() + std::chrono::milliseconds(5));
    std::unique_lock lock(wake_mutex_);
    wake_.wait_until(lock, due, [&] { return quit_.load() || !running_.load(); });
  }
}

void LiveMission::start() {
  running_.store(true);
  wake_.notify_all();
}

void LiveMission::pause() {
  running_.store(false);
  wake_.notify_all();
}

bool LiveMission::step() {
  std::lock_guard lock(run_mutex_);
  const bool more = run_->step();
  publish_locked();
  return more;
}

void LiveMission::reset(const std::string& world) {
  pause();
  auto options = options_;
  if (!world.empty()) options.world = world;
  auto fresh = std::make_unique<supervisor::MissionRun>(options);  // may throw: keep the old
  std::lock_guard lock(run_mutex_);
  options_ = options;
  run_ = std::move(fresh);
  publish_locked();
}

bool LiveMission::fire(const std::string& transition) {
  std::lock_guard lock(run_mutex_);
  const bool fired = run_->fire(transition);
  if (fired) publish_locked();
  return fired;
}

bool LiveMission::pin_loop_to_cpu(int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(thread_.native_handle(), sizeof set, &set) == 0;
}

void LiveMission::set_speed(double speed) {
  speed_.store(speed);
}

void LiveMission::inject_fault(const std::string& fault) {
  std::lock_guard lock(run_mutex_);
  run_->inject_fault(fault);
}

LiveMission::LoopStats LiveMission::loop_stats() const {
  std::lock_guard lock(run_mutex_);
  return loop_stats_;
}

Published LiveMission::latest() const {
  std::lock_guard lock(publish_mutex_);
  return latest_;
}

Published LiveMission::wait_newer(std::uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(publish_mutex_);
  published_.wait_for(lock, timeout, [&] { return latest_.sequence > after; });
  return latest_;
}

std::string LiveMission::net_json() const {
  std::lock_guard lock(run_mutex_);
  const auto& net = run_->supervisor().net();
  nlohmann::json j;
  j["name"] = net.name();
  const auto node = [](const auto& n) {
    nlohmann::json o = {{"id", n.id}, {"name", n.name}};
    if (n.position) o["position"] = {n.position->x, n.position->y};
    return o;
  };
  j["places"] = nlohmann::json::array();
  const auto& supervisor = run_->supervisor();
  for (std::size_t p = 0; p < net.place_count(); ++p) {
    auto o = node(net.place(p));
    o["activity"] = supervisor.activity_name(p);
    const auto style = run_->place_styles().find(net.place(p).id);
    if (style != run_->place_styles().end() && !style->second.color.empty())
      o["color"] = style->second.color;  // the path's colour on the trajectory SVG
    j["places"].push_back(o);
  }
  j["transitions"] = nlohmann::json::array();
  j["arcs"] = nlohmann::json::array();
  for (std::size_t t = 0; t < net.transition_count(); ++t) {
    auto o = node(net.transition(t));
    o["guard"] = supervisor.guard_text(t);
    j["transitions"].push_back(o);
    for (const auto& a : net.pre(t))
      j["arcs"].push_back(
          {{"from", net.place(a.place).id}, {"to", net.transition(t).id}, {"weight", a.weight}});
    for (const auto& a : net.post(t))
      j["arcs"].push_back(
          {{"from", net.transition(t).id}, {"to", net.place(a.place).id}, {"weight", a.weight}});
  }
  const auto m = net.initial_marking();
  for (std::size_t p = 0; p < m.size(); ++p)
    if (m[p] > 0) j["initial_marking"][net.place(p).id] = m[p];
  return j.dump();
}

std::string LiveMission::summary_json() const {
  std::lock_guard lock(run_mutex_);
  return supervisor::run_json(run_->result());
}

std::string LiveMission::fis_json() const {
  fuzzy::Engine engine;
  {
    std::lock_guard lock(run_mutex_);
    engine = run_->fis();
  }
  return monitor::fis_json(engine);  // sampled outside the lock: the loop keeps running
}

std::string LiveMission::map_json() const {
  std::lock_guard lock(run_mutex_);
  return run_->map_json();
}

std::string LiveMission::world_name() const {
  std::lock_guard lock(run_mutex_);
  return run_->world().name();
}

}  // namespace pfnav::monitor

namespace pfnav::monitor {

std::string world_json(const world::World& w) {
  nlohmann::json j = {{"name", w.name()}, {"width", w.width()}, {"height", w.height()}};
  j["obstacles"] = nlohmann::json::array();
  for (const auto& o : w.obstacles()) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const auto& v : o.polygon) polygon.push_back({v.x, v.y});
    j["obstacles"].push_back(polygon);
  }
  const auto& t = w.target();
  j["target"] = {{"x", t.center.x}, {"y", t.center.y}, {"radius", t.radius}, {"color", t.color}};
  j["start"] = {{"x", w.start().x}, {"y", w.start().y}, {"heading", w.start().heading}};
  return j.dump();
}

std::string LiveMission::world_json() const {
  std::lock_guard lock(run_mutex_);
  return monitor::world_json(run_->world());
}

}  // namespace pfnav::monitor
