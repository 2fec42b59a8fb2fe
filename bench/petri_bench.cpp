// Full state-space exploration of Model Checking Contest nets, checked against the contest's
// answers. Counters: states/s (one core) and bytes per stored state (state bytes + index).
//   build/release/bench/petri_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <filesystem>

#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/pnml.hpp"
#include "support/mcc_oracle.hpp"

namespace {

using namespace pfnav::petri;

void explore_model(benchmark::State& state, const std::string& model, bool graph) {
  const auto dir = pfnav::testing::mcc_dir() + "/" + model;
  if (!std::filesystem::exists(dir)) {
    state.SkipWithError(("missing " + dir).c_str());
    return;
  }
  const auto net = read_pnml_file(dir + "/model.pnml");
  const auto oracle = pfnav::testing::read_mcc_oracle(dir + "/oracle.txt");
  // Layout hints come from the P-invariants, computed once outside the timed loop (like a
  // tool's pre-processing); the loop is the exploration itself.
  const auto pinv = p_invariants(net);
  const LayoutHints hints = layout_from_invariants(net, pinv.vectors);
  ExplorationLimits limits;
  limits.build_graph = graph;
  std::uint64_t states = 0;
  double bytes_per_state = 0;
  std::size_t bits = 0;
  for (auto _ : state) {
    const auto space = explore(net, hints, limits);
    states = space.states;
    bytes_per_state = static_cast<double>(space.store_bytes()) / static_cast<double>(space.states);
    bits = space.codec->bits();
    if (space.states != oracle.value("STATES") || space.firings != oracle.value("TRANSITIONS")) {
      state.SkipWithError("state space differs from the contest's answer");
      return;
    }
    benchmark::DoNotOptimize(space.firings);
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["states_per_s"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_state"] = bytes_per_state;
  state.counters["bits_per_marking"] = static_cast<double>(bits);
}

void register_all() {
  for (const char* model : {"Kanban-PT-00005", "FMS-PT-00005", "Peterson-PT-3", "MAPK-PT-00008",
                            "Dekker-PT-015", "SharedMemory-PT-000010"}) {
    benchmark::RegisterBenchmark((std::string("explore/") + model).c_str(),
                                 [model](benchmark::State& s) { explore_model(s, model, false); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark((std::string("explore_with_graph/") + model).c_str(),
                                 [model](benchmark::State& s) { explore_model(s, model, true); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
