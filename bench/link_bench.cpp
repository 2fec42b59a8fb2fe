// The link's share of a control cycle over loopback UDP: one command to the robot emulator and
// its status back, then the sensor frame sent after it (LinkedRobot::execute + sense), with a
// zero-length motion so that only the link is timed. Reports the median and the 99th
// percentile; the target is p99 <= 1 ms.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "pfnav/link/emulator.hpp"
#include "pfnav/link/linked_robot.hpp"
#include "pfnav/link/transport.hpp"
#include "pfnav/robot/body.hpp"
#include "pfnav/simulation/simulation.hpp"

namespace {

using namespace pfnav;

void BM_ControlCycleOverLoopbackUdp(benchmark::State& state) {
  const supervisor::RunOptions o;
  const auto setup = supervisor::load_setup(o);
  robot::Body body(setup.body, setup.world, 1);
  std::unique_ptr<link::Transport> robot_end;
  int port = 0;
  for (int p = 41000; p < 41100 && !robot_end; ++p) {
    try {
      robot_end = link::open_transport("udp://127.0.0.1:" + std::to_string(p), link::Role::kRobot);
      port = p;
    } catch (const std::exception&) {
    }
  }
  if (!robot_end) {
    state.SkipWithError("no free UDP port");
    return;
  }
  link::RobotEmulator emulator(*robot_end, body, {});
  std::atomic<bool> stop{false};
  std::thread serving([&] { emulator.serve(stop); });
  auto pc = link::open_transport("udp://127.0.0.1:" + std::to_string(port), link::Role::kPc);
  link::LinkedRobot robot(*pc);
  if (!robot.connect(std::chrono::seconds(2))) state.SkipWithError("the emulator did not answer");
  std::vector<double> us;
  us.reserve(100000);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto outcome = robot.execute({robot::Motion::kPanCamera, 0});  // already there: 0 s
    const auto frame = robot.sense();
    benchmark::DoNotOptimize(outcome);
    benchmark::DoNotOptimize(frame);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  stop.store(true);
  serving.join();
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))];
  };
  state.counters["p50_us"] = at(0.50);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = us.back();
  state.counters["retransmissions"] = static_cast<double>(robot.stats().retransmissions);
}
BENCHMARK(BM_ControlCycleOverLoopbackUdp)->Unit(benchmark::kMicrosecond)->Iterations(20000);

}  // namespace

BENCHMARK_MAIN();
