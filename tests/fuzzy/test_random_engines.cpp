// Agreement with the fuzzylite 6 command line on seeded random engines (tests/support/random_fis:
// every term kind, hedge, norm, activation and defuzzifier; Mamdani, Takagi–Sugeno, Tsukamoto;
// chained outputs), 300 input rows each, within 1e-6 — on the compiled and the reference
// evaluator, row by row and in batches. 200 seeds in 20 shards, each seed an engine of any kind
// and one within the compiled evaluator's scope (which must then take it): 400 engines.
// PFNAV_FIS_ENGINES=N runs N seeds per shard instead (a longer soak). A failing engine is left
// in the test's temp folder.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"
#include "support/random_fis.hpp"

namespace pfnav::fuzzy {
namespace {

constexpr std::size_t kShards = 20;

std::size_t engines_per_shard() {
  const char* n = std::getenv("PFNAV_FIS_ENGINES");
  return n ? static_cast<std::size_t>(std::strtoul(n, nullptr, 10)) : 10;
}

bool same(double want, double got) {
  return (std::isnan(want) && std::isnan(got)) || want == got || std::fabs(want - got) <= 1e-6;
}

// fuzzylite's outputs for the engine's rows (inputs as the CLI read them, then outputs).
FldTable run_cli(const pfnav::testing::RandomFis& fis, const std::string& stem) {
  std::ofstream(stem + ".fll") << fis.fll;
  std::ostringstream in;
  for (std::size_t i = 0; i < fis.inputs.size(); ++i) in << (i ? " " : "") << fis.inputs[i];
  in << "\n";
  for (const auto& row : fis.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) in << (i ? " " : "") << format_fld_value(row[i]);
    in << "\n";
  }
  std::ofstream(stem + ".in.fld") << in.str();
  const std::string cmd = "fuzzylite -i " + stem + ".fll -of fld -d " + stem + ".in.fld -o " +
                          stem + ".out.fld -decimals 9 -dheader true -dinputs true >" + stem +
                          ".log 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "fuzzylite rejected " << stem << ".fll (see " << stem << ".log)";
    return {};
  }
  return read_fld(read_text_file(stem + ".out.fld"), stem + ".out.fld");
}

// Counts the cells where one way of evaluating differs from fuzzylite, reporting the first few.
std::size_t compare(const std::string& what, const FldTable& want, std::size_t n_in,
                    const std::vector<double>& got, std::size_t n_out, const std::string& file) {
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < want.rows.size(); ++r) {
    for (std::size_t o = 0; o < n_out; ++o) {
      const double w = want.rows[r][n_in + o], g = got[r * n_out + o];
      if (!same(w, g) && ++mismatches <= 3) {
        ADD_FAILURE() << file << " (" << what << ") row " << r + 1 << " output " << o
                      << ": fuzzylite " << w << ", pfnav " << g;
      }
    }
  }
  return mismatches;
}

void expect_agreement(std::uint64_t seed, bool fast_path) {
  const auto fis = pfnav::testing::random_fis(seed, fast_path);
  const std::string stem = ::testing::TempDir() + "/random_fis_" + std::to_string(getpid()) +
                           (fast_path ? "_fast_" : "_") + std::to_string(seed);
  const FldTable want = run_cli(fis, stem);
  if (want.rows.empty()) return;
  ASSERT_EQ(want.rows.size(), fis.rows.size()) << stem;
  const std::string file = stem + ".fll";
  const Engine model = read_fll(fis.fll, file);
  const std::size_t n_in = model.inputs.size(), n_out = model.outputs.size();
  std::vector<double> inputs;
  for (const auto& row : want.rows) inputs.insert(inputs.end(), row.begin(), row.begin() + n_in);
  std::size_t mismatches = 0;
  // The reference, then the compiled evaluator on each kernel path this CPU runs.
  std::vector<std::pair<Execution, KernelPath>> ways = {
      {Execution::kReference, KernelPath::kBaseline}};
  for (auto path : {KernelPath::kBaseline, KernelPath::kAvx2, KernelPath::kAvx512}) {
    if (kernel_path_available(path)) ways.push_back({Execution::kCompiled, path});
  }
  std::vector<double> first_compiled, first_batch;  // every path must give the same bits
  for (const auto& [execution, path] : ways) {
    const std::string name = execution == Execution::kCompiled
                                 ? std::string("compiled ") + kernel_path_name(path)
                                 : std::string("reference");
    {
      Evaluator ev(model, file, WeightedSemantics::kPerRule, execution, path);
      if (fast_path && execution == Execution::kCompiled) {
        EXPECT_TRUE(ev.compiled()) << file << ": " << ev.fast_path_note();
      }
      std::vector<double> got;
      for (std::size_t r = 0; r < want.rows.size(); ++r) {
        for (std::size_t i = 0; i < n_in; ++i) ev.set_input(i, inputs[r * n_in + i]);
        ev.process();
        for (std::size_t o = 0; o < n_out; ++o) got.push_back(ev.output(o));
      }
      mismatches += compare(name + ", row", want, n_in, got, n_out, file);
      if (execution == Execution::kCompiled) {
        if (first_compiled.empty()) first_compiled = got;
        EXPECT_TRUE(std::memcmp(first_compiled.data(), got.data(), got.size() * sizeof(double)) ==
                    0)
            << file << ": the " << kernel_path_name(path) << " kernels differ in some bit";
      }
    }
    Evaluator ev(model, file, WeightedSemantics::kPerRule, execution, path);
    std::vector<double> got(want.rows.size() * n_out);
    ev.process_batch(inputs.data(), want.rows.size(), got.data());
    mismatches += compare(name + ", batch", want, n_in, got, n_out, file);
    if (execution == Execution::kCompiled) {
      if (first_batch.empty()) first_batch = got;
      EXPECT_TRUE(std::memcmp(first_batch.data(), got.data(), got.size() * sizeof(double)) == 0)
          << file << ": the " << kernel_path_name(path) << " batch kernels differ in some bit";
    }
  }
  if (mismatches == 0) {
    for (const char* ext : {".fll", ".in.fld", ".out.fld", ".log"})
      std::remove((stem + ext).c_str());
  }
  EXPECT_EQ(mismatches, 0u) << file;
}

class RandomEngines : public ::testing::TestWithParam<std::size_t> {};

TEST_P(RandomEngines, AgreeWithTheFuzzyliteCli) {
  ASSERT_EQ(std::system("command -v fuzzylite >/dev/null"), 0)
      << "the fuzzylite CLI is needed (scripts/setup)";
  const std::size_t per_shard = engines_per_shard();
  for (std::size_t k = 0; k < per_shard; ++k) {
    const std::uint64_t seed = GetParam() * per_shard + k;
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (const bool fast_path : {false, true}) {
      try {
        expect_agreement(seed, fast_path);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "seed " << seed << (fast_path ? " (fast path)" : "") << ": " << e.what();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, RandomEngines, ::testing::Range<std::size_t>(0, kShards));

// Every bundled model with a reference table gives the same bits on every kernel path this CPU
// runs, row by row and in batches (the paths differ in vector width, not in arithmetic).
class KernelPaths : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelPaths, GiveTheSameBits) {
  std::filesystem::path fll = GetParam();
  if (fll.is_relative()) fll = pfnav::testing::fuzzylite_examples() / fll;
  auto fld = fll;
  fld.replace_extension(".fld");
  const Engine model = read_fll(read_text_file(fll.string()), fll.string());
  const auto table = read_fld(read_text_file(fld.string()), fld.string());
  const std::size_t n_in = model.inputs.size(), n_out = model.outputs.size();
  std::vector<double> inputs;
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < n_in; ++i) {
      std::size_t c = 0;
      while (c < table.header.size() && table.header[c] != model.inputs[i].name) ++c;
      inputs.push_back(c < row.size() ? row[c] : kNaN);
    }
  }
  const std::size_t rows = table.rows.size();
  std::vector<double> first_row, first_batch;
  for (auto path : {KernelPath::kBaseline, KernelPath::kAvx2, KernelPath::kAvx512}) {
    if (!kernel_path_available(path)) continue;
    Evaluator ev(model, fll.string(), WeightedSemantics::kPerRule, Execution::kCompiled, path);
    std::vector<double> by_row, batch(rows * n_out);
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t i = 0; i < n_in; ++i) ev.set_input(i, inputs[r * n_in + i]);
      ev.process();
      for (std::size_t o = 0; o < n_out; ++o) by_row.push_back(ev.output(o));
    }
    Evaluator eb(model, fll.string(), WeightedSemantics::kPerRule, Execution::kCompiled, path);
    eb.process_batch(inputs.data(), rows, batch.data());
    if (first_row.empty()) {
      first_row = by_row;
      first_batch = batch;
      continue;
    }
    EXPECT_EQ(std::memcmp(first_row.data(), by_row.data(), by_row.size() * sizeof(double)), 0)
        << kernel_path_name(path) << " rows";
    EXPECT_EQ(std::memcmp(first_batch.data(), batch.data(), batch.size() * sizeof(double)), 0)
        << kernel_path_name(path) << " batch";
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, KernelPaths,
                         ::testing::ValuesIn(pfnav::testing::fis_models(true)),
                         pfnav::testing::sanitized_param_name);

// The engine a held-out check found first (NormalizedSum aggregation): fuzzylite gives 40.
TEST(RandomEngines, NormalizedSumReproAgrees) {
  const std::string dir = std::string(PFNAV_SOURCE_DIR) + "/tests/data/fuzzy/";
  Evaluator ev(read_fll(read_text_file(dir + "fis-disagreement.fll"), "fis-disagreement.fll"));
  const auto rows = read_fld(read_text_file(dir + "fis-disagreement-input.fld"), "input.fld");
  for (std::size_t i = 0; i < 3; ++i) ev.set_input(i, rows.rows[0][i]);
  ev.process();
  EXPECT_NEAR(ev.output(0), 40.0, 1e-6);
  EXPECT_NEAR(ev.output(1), 0.915, 1e-6);
}

}  // namespace
}  // namespace pfnav::fuzzy
