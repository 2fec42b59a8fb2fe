// The live monitor under load: a mission streamed at about 50 cycles per second to no client and
// to 10 Server-Sent-Events clients at once, the clients in a separate process (as browsers are).
// Reports the latency from a cycle's publication to each client (p50, p99, max) and the control
// loop's own CPU time per cycle with and without the clients.
// Targets: latency < 100 ms; the loop's cycle time unchanged within 5 %.
//
// Every phase runs the same deterministic mission for the same number of cycles, so the loop
// does identical work in each; phases alternate (none, clients, none, clients, ...) so that a
// drift of the machine's speed hits both alike, and the ratio is reported per round and as the
// median over the rounds.
//   build/release/bench/monitor_bench [--rounds R (5)] [--cycles N (300)] [--clients C (10)]
//   [--pin]
// --pin: the control loop on CPU 0, everything else (server, clients) on CPU 1.
// Internal: monitor_bench --client-process PORT COUNT (the clients' process; prints "ready"
// once every client has its first event, then, when the server ends the streams, one line
// "id steady-clock-ns" per event received).

#include <httplib.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pfnav/monitor/server.hpp"

using namespace pfnav;
using Clock = std::chrono::steady_clock;

namespace {

std::int64_t nanoseconds(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

// The clients' side: COUNT SSE connections, each recording when every event arrived.
int client_process(int port, int count) {
  struct Received {
    std::uint64_t id;
    std::int64_t at_ns;
  };
  std::vector<std::vector<Received>> received(static_cast<std::size_t>(count));
  std::atomic<int> connected{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < count; ++c) {
    clients.emplace_back([&, c] {
      auto& mine = received[static_cast<std::size_t>(c)];
      mine.reserve(4096);
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(5, 0);
      std::string buffer;
      bool first = true;
      client.Get("/api/events", [&](const char* data, std::size_t size) {
        const auto now = nanoseconds(Clock::now());
        buffer.append(data, size);
        for (std::size_t at; (at = buffer.find("\n\n")) != std::string::npos;) {
          if (buffer.rfind("id: ", 0) == 0) {
            mine.push_back({std::strtoull(buffer.c_str() + 4, nullptr, 10), now});
            if (first) {
              first = false;
              connected.fetch_add(1);
            }
          }
          buffer.erase(0, at + 2);
        }
        return true;
      });
    });
  }
  while (connected.load() < count) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::printf("ready\n");
  std::fflush(stdout);
  for (auto& c : clients) c.join();  // the server ends the streams
  for (const auto& mine : received)
    for (const auto& r : mine)
      std::printf("%llu %lld\n", static_cast<unsigned long long>(r.id),
                  static_cast<long long>(r.at_ns));
  return 0;
}

struct Phase {
  double cpu_us_per_cycle = 0, wall_us_per_cycle = 0, cycles_per_s = 0;
  std::vector<double> cycle_cpu_us;  // each cycle's own (robust to the VM's rare preemptions)
  std::vector<double> late_ms;       // how late each cycle started (the pacing's jitter)
  std::vector<double> latency_ms;
};

Phase run_phase(const std::string& self, int clients, std::uint64_t cycles, bool pin) {
  supervisor::RunOptions o;
  o.world = "corridor";  // a long mission (it times out at 900 s): it outlasts the phase
  // About 1.1 s of simulated time per cycle: at 55× the loop makes about 50 cycles per second.
  monitor::LiveMission mission(o, 55);
  if (pin && !mission.pin_loop_to_cpu(0)) {
    std::fprintf(stderr, "monitor_bench: cannot pin the control loop to CPU 0\n");
    std::exit(1);
  }
  monitor::ServerOptions so;
  so.port = 0;
  monitor::MonitorServer server(mission, so);
  const int port = server.bind();
  std::thread serving([&] { server.serve(); });
  // When each cycle was published (the mission stamps it), and each cycle's CPU time (the loop
  // sleeps at least 5 ms between cycles: the statistics are read before the next one).
  Phase phase;
  std::map<std::uint64_t, std::int64_t> published;
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    std::uint64_t last = 0;
    auto stats = mission.loop_stats();
    while (!done) {
      const auto p = mission.wait_newer(last, std::chrono::milliseconds(50));
      if (p.sequence > last) published[p.sequence] = nanoseconds(p.at);
      last = p.sequence;
      const auto now = mission.loop_stats();
      if (now.cycles == stats.cycles + 1) {
        phase.cycle_cpu_us.push_back((now.step_cpu_seconds - stats.step_cpu_seconds) * 1e6);
        phase.late_ms.push_back((now.late_seconds - stats.late_seconds) * 1e3);
      }
      stats = now;
    }
  });
  FILE* clients_out = nullptr;
  if (clients > 0) {
    const auto command =
        self + " --client-process " + std::to_string(port) + " " + std::to_string(clients);
    clients_out = popen(command.c_str(), "r");
    char line[64] = {};
    if (!clients_out || !std::fgets(line, sizeof line, clients_out) ||
        std::strncmp(line, "ready", 5) != 0) {
      std::fprintf(stderr, "monitor_bench: the clients' process did not start\n");
      std::exit(1);
    }
  }
  const auto first_live = mission.latest().sequence + 1;  // what was sent before start: not counted
  const auto before = mission.loop_stats();
  const auto t0 = Clock::now();
  mission.start();
  while (mission.loop_stats().cycles - before.cycles < cycles)
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  mission.pause();
  const auto after = mission.loop_stats();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last events arrive
  done = true;
  watcher.join();
  server.stop();
  serving.join();
  if (clients_out) {
    unsigned long long id = 0;
    long long at_ns = 0;
    while (std::fscanf(clients_out, "%llu %lld", &id, &at_ns) == 2) {
      const auto it = published.find(id);
      if (id >= first_live && it != published.end())
        phase.latency_ms.push_back(static_cast<double>(at_ns - it->second) * 1e-6);
    }
    pclose(clients_out);
  }
  const auto n = static_cast<double>(after.cycles - before.cycles);
  phase.cpu_us_per_cycle = (after.step_cpu_seconds - before.step_cpu_seconds) * 1e6 / n;
  phase.wall_us_per_cycle = (after.step_seconds - before.step_seconds) * 1e6 / n;
  phase.cycles_per_s = n / wall;
  return phase;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

int usage() {
  std::fprintf(
      stderr,
      "usage: monitor_bench [--rounds R (5)] [--cycles N (300)] [--clients C (10)] [--pin]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--client-process") == 0)
    return client_process(std::atoi(argv[2]), std::atoi(argv[3]));
  int rounds = 5, clients = 10;
  std::uint64_t cycles = 300;
  bool pin = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--pin") {
      pin = true;
      continue;
    }
    if (i + 1 >= argc) return usage();
    const long value = std::atol(argv[++i]);
    if (value <= 0) return usage();
    if (arg == "--rounds")
      rounds = static_cast<int>(value);
    else if (arg == "--cycles")
      cycles = static_cast<std::uint64_t>(value);
    else if (arg == "--clients")
      clients = static_cast<int>(value);
    else
      return usage();
  }
  if (pin) {  // everything but the control loop (which pins itself to CPU 0) on CPU 1
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(1, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) {
      std::fprintf(stderr, "monitor_bench: --pin needs two CPUs\n");
      return 1;
    }
  }
  std::printf("%d rounds of %llu cycles, no clients then %d clients in another process\n", rounds,
              static_cast<unsigned long long>(cycles), clients);
  // Each round: no clients, clients, no clients again (the two without bracket the one with,
  // so a drift of the machine's speed cancels; their ratio shows the measurement's own noise).
  std::printf(
      "round | cycles/s: alone, clients | late start p99 ms: alone, clients | loop CPU us/cycle "
      "(median): alone, clients, alone | clients/alone | alone/alone | latency p50/p99/max ms\n");
  std::vector<double> ratios, noise, latency, late_alone, late_loaded, rate_ratio;
  for (int r = 1; r <= rounds; ++r) {
    const auto before = run_phase(argv[0], 0, cycles, pin);
    const auto loaded = run_phase(argv[0], clients, cycles, pin);
    const auto after = run_phase(argv[0], 0, cycles, pin);
    const double a1 = quantile(before.cycle_cpu_us, 0.5), b = quantile(loaded.cycle_cpu_us, 0.5),
                 a2 = quantile(after.cycle_cpu_us, 0.5);
    ratios.push_back(100 * b / ((a1 + a2) / 2));
    noise.push_back(100 * a2 / a1);
    rate_ratio.push_back(100 * loaded.cycles_per_s /
                         ((before.cycles_per_s + after.cycles_per_s) / 2));
    late_alone.insert(late_alone.end(), before.late_ms.begin(), before.late_ms.end());
    late_alone.insert(late_alone.end(), after.late_ms.begin(), after.late_ms.end());
    late_loaded.insert(late_loaded.end(), loaded.late_ms.begin(), loaded.late_ms.end());
    latency.insert(latency.end(), loaded.latency_ms.begin(), loaded.latency_ms.end());
    std::printf(
        "%5d | %.1f, %.1f | %.2f, %.2f | %.1f, %.1f, %.1f | %.1f %% | %.1f %% | %.2f / %.2f / "
        "%.2f (%zu events)\n",
        r, before.cycles_per_s, loaded.cycles_per_s, quantile(before.late_ms, 0.99),
        quantile(loaded.late_ms, 0.99), a1, b, a2, ratios.back(), noise.back(),
        quantile(loaded.latency_ms, 0.5), quantile(loaded.latency_ms, 0.99),
        quantile(loaded.latency_ms, 1.0), loaded.latency_ms.size());
  }
  std::printf(
      "control loop with %d clients, of alone (median of the rounds, their range):\n"
      "  cycles per second %.2f %% (%.2f .. %.2f %%)\n"
      "  late cycle starts p50 / p99 / max: alone %.2f / %.2f / %.2f ms, clients %.2f / %.2f / "
      "%.2f ms\n"
      "  loop CPU per cycle %.1f %% (%.1f .. %.1f %%); alone against alone %.1f %% (%.1f .. %.1f "
      "%%)\n"
      "latency to the clients over all rounds: %zu events, p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
      clients, quantile(rate_ratio, 0.5), quantile(rate_ratio, 0), quantile(rate_ratio, 1),
      quantile(late_alone, 0.5), quantile(late_alone, 0.99), quantile(late_alone, 1),
      quantile(late_loaded, 0.5), quantile(late_loaded, 0.99), quantile(late_loaded, 1),
      quantile(ratios, 0.5), quantile(ratios, 0), quantile(ratios, 1), quantile(noise, 0.5),
      quantile(noise, 0), quantile(noise, 1), latency.size(), quantile(latency, 0.5),
      quantile(latency, 0.99), quantile(latency, 1.0));
  return 0;
}
