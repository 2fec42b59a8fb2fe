// The live monitor under load: a mission streamed at about 50 cycles per second to 0 and to 10
// Server-Sent-Events clients at once. Reports the latency from a cycle's publication to each
// client (p50, p99, max) and the control loop's time per cycle with and without the clients.
// Targets: latency < 100 ms; the loop's cycle time unchanged within 5 %: its own CPU time per
// cycle (on a 2-core machine the clients' threads in this process compete for the cores, so the
// wall time per cycle also shows the contention, not the loop waiting).
//   build/release/bench/monitor_bench [seconds per phase, default 6]

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pfnav/monitor/server.hpp"

using namespace pfnav;
using Clock = std::chrono::steady_clock;

namespace {

struct Phase {
  double us_per_cycle = 0, cpu_us_per_cycle = 0, cycles_per_s = 0;
  std::vector<double> latency_ms;
};

Phase run_phase(int clients, double seconds) {
  supervisor::RunOptions o;
  o.world = "corridor";  // a long mission (it times out at 900 s): it runs through the phase
  // About 1.1 s of simulated time per cycle: at 55× the loop makes about 50 cycles per second.
  monitor::LiveMission mission(o, 55);
  monitor::ServerOptions so;
  so.port = 0;
  monitor::MonitorServer server(mission, so);
  const int port = server.bind();
  std::thread serving([&] { server.serve(); });
  // When each cycle was published, sampled by polling (to well under a millisecond).
  std::map<std::uint64_t, Clock::time_point> published;
  std::mutex mutex;
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    std::uint64_t last = 0;
    while (!done) {
      const auto p = mission.wait_newer(last, std::chrono::milliseconds(50));
      if (p.sequence > last) {
        std::lock_guard lock(mutex);
        published[p.sequence] = Clock::now();
        last = p.sequence;
      }
    }
  });
  Phase phase;
  std::vector<std::thread> readers;
  for (int c = 0; c < clients; ++c) {
    readers.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(2, 0);
      std::string buffer;
      client.Get("/api/events", [&](const char* data, std::size_t size) {
        const auto now = Clock::now();
        buffer.append(data, size);
        for (std::size_t at; (at = buffer.find("\n\n")) != std::string::npos;) {
          const auto event = buffer.substr(0, at);
          buffer.erase(0, at + 2);
          if (event.rfind("id: ", 0) != 0) continue;
          const auto id = std::stoull(event.substr(4));
          std::lock_guard lock(mutex);
          const auto it = published.find(id);
          if (it != published.end())
            phase.latency_ms.push_back(
                std::chrono::duration<double, std::milli>(now - it->second).count());
        }
        return !done.load();
      });
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // clients connected
  const auto before = mission.loop_stats();
  const auto t0 = Clock::now();
  mission.start();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  mission.pause();
  const auto after = mission.loop_stats();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  done = true;
  server.stop();
  serving.join();
  for (auto& r : readers) r.join();
  watcher.join();
  const auto cycles = static_cast<double>(after.cycles - before.cycles);
  phase.us_per_cycle = cycles > 0 ? (after.step_seconds - before.step_seconds) * 1e6 / cycles : 0;
  phase.cpu_us_per_cycle =
      cycles > 0 ? (after.step_cpu_seconds - before.step_cpu_seconds) * 1e6 / cycles : 0;
  phase.cycles_per_s = cycles / wall;
  return phase;
}

double at(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 6.0;
  const auto alone = run_phase(0, seconds);
  const auto loaded = run_phase(10, seconds);
  const auto ratio = [](double a, double b) { return b > 0 ? 100 * a / b : 0.0; };
  std::printf("control loop, no clients: %.1f us CPU (%.1f us wall) per cycle, %.1f cycles/s\n",
              alone.cpu_us_per_cycle, alone.us_per_cycle, alone.cycles_per_s);
  std::printf(
      "control loop, 10 clients: %.1f us CPU (%.1f us wall) per cycle, %.1f cycles/s: CPU %.1f %% "
      "and wall %.1f %% of alone\n",
      loaded.cpu_us_per_cycle, loaded.us_per_cycle, loaded.cycles_per_s,
      ratio(loaded.cpu_us_per_cycle, alone.cpu_us_per_cycle),
      ratio(loaded.us_per_cycle, alone.us_per_cycle));
  std::printf("latency to 10 clients: %zu events, p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
              loaded.latency_ms.size(), at(loaded.latency_ms, 0.5), at(loaded.latency_ms, 0.99),
              at(loaded.latency_ms, 1.0));
  return 0;
}
