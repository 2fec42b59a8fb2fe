// Full state-space exploration of Model Checking Contest nets, checked against the contest's
// answers. Counters: states/s (one core) and bytes per stored state (state bytes + index).
//   build/release/bench/petri_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <unordered_set>

#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/pnml.hpp"
#include "support/mcc_oracle.hpp"

namespace {

using namespace pfnav::petri;

// Every answer of oracle.txt that the exploration determines; liveness only with the graph.
std::string check_against_oracle(const Net& net, const StateSpace& space,
                                 const pfnav::testing::MccOracle& oracle) {
  Tokens bound = 0;
  for (auto b : space.place_bound) bound = std::max(bound, b);
  if (space.states != oracle.value("STATES")) return "STATES differs from the contest's answer";
  if (space.firings != oracle.value("TRANSITIONS")) return "TRANSITIONS differs";
  if (bound != oracle.value("MAX_TOKEN_IN_PLACE")) return "MAX_TOKEN_IN_PLACE differs";
  if (space.max_tokens_in_marking != oracle.value("MAX_TOKEN_PER_MARKING")) {
    return "MAX_TOKEN_PER_MARKING differs";
  }
  if (auto v = oracle.formula("ReachabilityDeadlock"); v && (space.deadlock_count > 0) != *v) {
    return "ReachabilityDeadlock differs";
  }
  if (auto v = oracle.formula("OneSafe"); v && (bound <= 1) != *v) return "OneSafe differs";
  const bool quasi = std::all_of(space.transition_enabled.begin(), space.transition_enabled.end(),
                                 [](bool b) { return b; });
  if (auto v = oracle.formula("QuasiLiveness"); v && quasi != *v) return "QuasiLiveness differs";
  if (space.graph) {
    const auto scc = analyse_components(net, space);
    if (auto v = oracle.formula("Liveness"); v && scc.live != *v) return "Liveness differs";
  }
  return {};
}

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
    state.PauseTiming();
    const auto error = check_against_oracle(net, space, oracle);
    state.ResumeTiming();
    if (!error.empty()) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(space.firings);
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["states_per_s"] = benchmark::Counter(
      static_cast<double>(states), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_state"] = bytes_per_state;
  state.counters["bits_per_marking"] = static_cast<double>(bits);
}

// The peer measured in the same run: the textbook explorer (a hash set of marking vectors and
// a FIFO queue), as most tools start out.
struct VectorHash {
  std::size_t operator()(const Marking& m) const {
    std::size_t h = 0;
    for (auto v : m) h = h * 1000003u ^ v;
    return h;
  }
};

void explore_naive(benchmark::State& state, const std::string& model) {
  const auto dir = pfnav::testing::mcc_dir() + "/" + model;
  const auto net = read_pnml_file(dir + "/model.pnml");
  const auto oracle = pfnav::testing::read_mcc_oracle(dir + "/oracle.txt");
  std::uint64_t states = 0;
  for (auto _ : state) {
    std::unordered_set<Marking, VectorHash> seen{net.initial_marking()};
    std::deque<Marking> queue{net.initial_marking()};
    std::uint64_t firings = 0;
    while (!queue.empty()) {
      const Marking m = std::move(queue.front());
      queue.pop_front();
      for (std::size_t t = 0; t < net.transition_count(); ++t) {
        auto next = fire(net, m, t);
        if (!next) continue;
        ++firings;
        if (seen.insert(*next).second) queue.push_back(std::move(*next));
      }
    }
    states = seen.size();
    if (states != oracle.value("STATES") || firings != oracle.value("TRANSITIONS")) {
      state.SkipWithError("naive state space differs from the contest's answer");
      return;
    }
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["states_per_s"] = benchmark::Counter(
      static_cast<double>(states), benchmark::Counter::kIsIterationInvariantRate);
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
    benchmark::RegisterBenchmark((std::string("explore_naive/") + model).c_str(),
                                 [model](benchmark::State& s) { explore_naive(s, model); })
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
