// One full sensing step of the simulated robot in config2 — three IR readings (three rays each)
// and one camera frame (occlusion columns) — from poses spread over the free arena, as a
// mission's control cycle does it. Issue 4's target: <= 10 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "pfnav/robot/body.hpp"
#include "pfnav/world/world.hpp"

namespace {

using namespace pfnav;

// aim: the camera panned at the target (its worst case: every occlusion column is cast).
void sensing_step(benchmark::State& state, bool aim) {
  const auto w = world::read_world_file(std::string(PFNAV_SOURCE_DIR) + "/worlds/config2.yaml");
  const auto p = robot::read_body_file(std::string(PFNAV_SOURCE_DIR) + "/models/bioloid.yaml");
  robot::IrArray ir(p.ir);
  robot::Camera camera(p.camera);
  robot::Rng rng(7);
  // Free poses, facing anywhere, the camera panned anywhere.
  std::vector<std::pair<world::Pose, double>> poses;
  std::uniform_real_distribution<double> ux(0.1, 1.9), uy(0.1, 1.8), ua(-3.14, 3.14), up(-1.5, 1.5);
  while (poses.size() < 1024) {
    const world::Pose pose{ux(rng), uy(rng), ua(rng)};
    if (w.disk_collides({pose.x, pose.y}, p.footprint_radius_m, true)) continue;
    double pan = up(rng);
    if (aim) {
      const auto to = w.target().center - world::Vec2{pose.x, pose.y};
      pan = world::wrap_angle(std::atan2(to.y, to.x) - pose.heading);
      if (std::fabs(pan) > 1.5) continue;
    }
    poses.push_back({pose, pan});
  }
  std::size_t k = 0, seen = 0;
  double t = 0;
  for (auto _ : state) {
    const auto& [pose, pan] = poses[k++ & 1023];
    t += p.ir.period_s;  // a fresh IR measurement every step
    const auto counts = ir.read(w, pose, true, t, &rng);
    const auto frame = camera.capture(w, pose, pan, true, &rng);
    benchmark::DoNotOptimize(counts);
    seen += static_cast<std::size_t>(frame.count);
  }
  state.counters["target_seen"] =
      static_cast<double>(seen) / static_cast<double>(state.iterations());
}
void BM_SensingStep(benchmark::State& state) {
  sensing_step(state, false);
}
void BM_SensingStepAimedAtTheTarget(benchmark::State& state) {
  sensing_step(state, true);
}
BENCHMARK(BM_SensingStep);
BENCHMARK(BM_SensingStepAimedAtTheTarget);

}  // namespace

BENCHMARK_MAIN();
