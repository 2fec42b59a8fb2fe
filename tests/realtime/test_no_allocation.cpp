// The real-time path allocates nothing: a FIS evaluation (row and batch, once warmed up) and a
// supervisor control cycle counted with a replaced global operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/navigation/wall_follower.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/robot/simulated_robot.hpp"
#include "pfnav/supervisor/supervisor.hpp"
#include "pfnav/world/world.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// Under AddressSanitizer the sanitizer owns operator new (libraries reach its version, and
// mixing the two is an error), so the counting replacement and these tests are left out there.
#ifndef PFNAV_SANITIZED
void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

namespace pfnav {
namespace {

const std::string kFis = std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll";

#ifdef PFNAV_SANITIZED
#define SKIP_UNDER_SANITIZERS() GTEST_SKIP() << "allocations are not counted under sanitizers"
#else
#define SKIP_UNDER_SANITIZERS() (void)0
#endif

TEST(RealTime, AFisEvaluationAllocatesNothing) {
  SKIP_UNDER_SANITIZERS();
  fuzzy::Evaluator ev(fuzzy::read_fll_file(kFis), kFis);
  ASSERT_TRUE(ev.compiled());
  std::vector<double> in(3 * 300), out(2 * 300);
  for (std::size_t k = 0; k < in.size(); ++k) in[k] = 20 + static_cast<double>(k % 111);
  ev.process_batch(in.data(), 300, out.data());  // warms the batch buffers up
  const long before = allocations;
  for (int r = 0; r < 100; ++r) {
    for (std::size_t i = 0; i < 3; ++i) ev.set_input(i, 20.0 + r + 10.0 * static_cast<double>(i));
    ev.process();
  }
  ev.process_batch(in.data(), 300, out.data());
  EXPECT_EQ(allocations - before, 0);
}

TEST(RealTime, TheNavigatorsDecisionAllocatesNothing) {
  SKIP_UNDER_SANITIZERS();
  navigation::WallFollower nav(fuzzy::read_fll_file(kFis), kFis);
  nav.decide({50, 50, 50});
  const long before = allocations;
  for (int r = 0; r < 100; ++r) nav.decide({20.0 + r, 130.0 - r, 60});
  EXPECT_EQ(allocations - before, 0);
}

// Runs `mission` in config2 for a while, then counts the allocations of the next cycles.
void expect_cycles_allocate_nothing(const std::string& mission_file, bool configured) {
  const std::string models = std::string(PFNAV_SOURCE_DIR) + "/models/";
  const auto mission = supervisor::read_mission_file(models + mission_file);
  const auto w = world::read_world_file(std::string(PFNAV_SOURCE_DIR) + "/worlds/config2.yaml");
  const auto params = robot::read_body_file(models + "bioloid.yaml");
  const auto ir = perception::read_ir_calibration(models + "ir-calibration.csv");
  navigation::WallFollower nav(fuzzy::read_fll_file(kFis), kFis);
  robot::Body body(params, w, 3);
  robot::SimulatedRobot port(body);
  supervisor::Variables vars;
  supervisor::Context ctx(port, vars, nav, ir, params.camera, body.camera().focal_px());
  if (configured) {  // the body, and the mission's navigation (its map, when it keeps one)
    ctx.set_body(params);
    ctx.set_mission(mission, 3);
  }
  supervisor::Supervisor sup(mission, ctx);
  for (int k = 0; k < 20; ++k) sup.cycle();  // every activity entered at least once
  const long before = allocations;
  int cycles = 0;
  while (cycles < 300 && sup.cycle()) ++cycles;
  EXPECT_GT(cycles, 50);
  EXPECT_EQ(allocations - before, 0) << "over " << cycles << " cycles";
}

TEST(RealTime, ASupervisorControlCycleAllocatesNothing) {
  SKIP_UNDER_SANITIZERS();
  expect_cycles_allocate_nothing("mission-robust.yaml", false);
}

// The map mission: the grid's updates, the localizer, the costmap, Dijkstra, the exploration
// goals and the walks' checks, all on what was allocated when the mission started.
TEST(RealTime, AMapMissionsControlCycleAllocatesNothing) {
  SKIP_UNDER_SANITIZERS();
  expect_cycles_allocate_nothing("mission-map.yaml", true);
}

}  // namespace
}  // namespace pfnav
