// The FIS evaluators on the models of the fuzzylite comparison (bench/fis-vs-fuzzylite), each
// over every row of the model's FLD table: the compiled path and the batch API on every kernel
// path this CPU runs (x86-64, x86-64-v3, x86-64-v4: the name says which), and the reference
// interpreter. Counter per_eval: seconds per evaluation; the label names the path that ran.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"

namespace {

using pfnav::fuzzy::Evaluator;
using pfnav::fuzzy::Execution;
using pfnav::fuzzy::KernelPath;

struct Model {
  const char* name;
  std::string path;  // without extension
};

std::vector<Model> models() {
  const std::string examples = "/usr/share/doc/fuzzylite/examples/";
  return {{"mamdani/SimpleDimmer", examples + "mamdani/SimpleDimmer"},
          {"mamdani/ObstacleAvoidance", examples + "mamdani/ObstacleAvoidance"},
          {"takagi-sugeno/ObstacleAvoidance", examples + "takagi-sugeno/ObstacleAvoidance"},
          {"wall-follower", std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower"}};
}

// The FLD's input columns as rows of the engine's inputs, in model order.
std::vector<double> input_rows(const Evaluator& ev, const pfnav::fuzzy::FldTable& table) {
  const std::size_t n = ev.engine().inputs.size();
  std::vector<double> rows(table.rows.size() * n, 0.0);
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const auto i = ev.find_input(table.header[c]);
    if (!i) continue;
    for (std::size_t r = 0; r < table.rows.size(); ++r) rows[r * n + *i] = table.rows[r][c];
  }
  return rows;
}

void run(benchmark::State& state, const Model& m, Execution execution, bool batch,
         KernelPath kernels) {
  Evaluator ev(pfnav::fuzzy::read_fll_file(m.path + ".fll"), m.path + ".fll",
               pfnav::fuzzy::WeightedSemantics::kPerRule, execution, kernels);
  const auto table = pfnav::fuzzy::read_fld(pfnav::read_text_file(m.path + ".fld"));
  const auto rows = input_rows(ev, table);
  const std::size_t n_in = ev.engine().inputs.size(), n_out = ev.engine().outputs.size();
  const std::size_t count = table.rows.size();
  std::vector<double> out(count * n_out);
  for (auto _ : state) {
    if (batch) {
      ev.process_batch(rows.data(), count, out.data());
    } else {
      for (std::size_t r = 0; r < count; ++r) {
        for (std::size_t i = 0; i < n_in; ++i) ev.set_input(i, rows[r * n_in + i]);
        ev.process();
      }
    }
    benchmark::DoNotOptimize(ev.output(0));
    benchmark::ClobberMemory();
  }
  // Seconds per evaluation (printed with an SI prefix: 40n is 40 ns).
  state.counters["per_eval"] =
      benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
  state.SetLabel(ev.compiled() ? std::string("compiled, ") + kernel_path_name(ev.kernel_path())
                               : ev.fast_path_note());
}

const bool registered = [] {
  for (const auto& m : models()) {
    for (auto path : {KernelPath::kBaseline, KernelPath::kAvx2, KernelPath::kAvx512}) {
      if (!pfnav::fuzzy::kernel_path_available(path)) continue;
      const std::string suffix = std::string("/") + kernel_path_name(path) + "/" + m.name;
      benchmark::RegisterBenchmark(("compiled" + suffix).c_str(), run, m, Execution::kCompiled,
                                   false, path);
      benchmark::RegisterBenchmark(("batch" + suffix).c_str(), run, m, Execution::kCompiled, true,
                                   path);
    }
    benchmark::RegisterBenchmark((std::string("reference/") + m.name).c_str(), run, m,
                                 Execution::kReference, false, KernelPath::kBaseline);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
