// The FIS evaluators on the models of the fuzzylite comparison (bench/fis-vs-fuzzylite), each
// over every row of the model's FLD table: the compiled path, the reference interpreter, and
// the batch API. Counter per_eval: seconds per evaluation.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"

namespace {

using pfnav::fuzzy::Evaluator;
using pfnav::fuzzy::Execution;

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

void run(benchmark::State& state, const Model& m, Execution execution, bool batch) {
  Evaluator ev(pfnav::fuzzy::read_fll_file(m.path + ".fll"), m.path + ".fll",
               pfnav::fuzzy::WeightedSemantics::kPerRule, execution);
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
  state.SetLabel(ev.compiled() ? "compiled" : ev.fast_path_note());
}

const bool registered = [] {
  for (const auto& m : models()) {
    benchmark::RegisterBenchmark((std::string("compiled/") + m.name).c_str(), run, m,
                                 Execution::kCompiled, false);
    benchmark::RegisterBenchmark((std::string("batch/") + m.name).c_str(), run, m,
                                 Execution::kCompiled, true);
    benchmark::RegisterBenchmark((std::string("reference/") + m.name).c_str(), run, m,
                                 Execution::kReference, false);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
