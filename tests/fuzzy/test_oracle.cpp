// Agreement with the fuzzylite 6 command line (the test oracle; pfnav does not link it) on 1000
// seeded random inputs per bundled example, drawn over each input's range, evaluated in order.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"

namespace pfnav::fuzzy {
namespace {

// The bundled examples (relative to the examples folder) and pfnav's own models (absolute).
std::vector<std::string> models_and_examples() {
  auto all = pfnav::testing::fuzzylite_example_models(false);
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(PFNAV_SOURCE_DIR) + "/models")) {
    if (e.path().extension() == ".fll") all.push_back(e.path().string());
  }
  return all;
}

class FuzzyliteOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzyliteOracle, AgreesOnRandomInputs) {
  ASSERT_EQ(std::system("command -v fuzzylite >/dev/null"), 0)
      << "the fuzzylite CLI is needed (scripts/setup)";
  const std::filesystem::path fll = pfnav::testing::fuzzylite_examples() / GetParam();
  Evaluator ev(read_fll(read_text_file(fll.string()), fll.string()), fll.string());
  const auto& engine = ev.engine();
  std::mt19937_64 rng(20261212);
  std::ostringstream inputs;
  for (std::size_t i = 0; i < engine.inputs.size(); ++i)
    inputs << (i ? " " : "") << engine.inputs[i].name;
  inputs << "\n";
  std::vector<std::vector<double>> rows(1000, std::vector<double>(engine.inputs.size()));
  for (auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      const auto& v = engine.inputs[i];
      std::uniform_real_distribution<double> d(v.minimum, v.maximum);
      row[i] = std::round(d(rng) * 1e9) / 1e9;  // exactly representable in the 9-decimal file
      inputs << (i ? " " : "") << format_fld_value(row[i]);
    }
    inputs << "\n";
  }
  const std::string stem = ::testing::TempDir() + "/oracle_" + std::to_string(getpid());
  std::ofstream(stem + ".in.fld") << inputs.str();
  const std::string cmd = "fuzzylite -i '" + fll.string() + "' -of fld -d " + stem + ".in.fld -o " +
                          stem + ".out.fld -decimals 9 -dheader true -dinputs true >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto expected = read_fld(read_text_file(stem + ".out.fld"), stem + ".out.fld");
  ASSERT_EQ(expected.rows.size(), rows.size());
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t i = 0; i < rows[r].size(); ++i) ev.set_input(i, expected.rows[r][i]);
    ev.process();
    for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
      const double want = expected.rows[r][engine.inputs.size() + o], got = ev.output(o);
      const bool same =
          (std::isnan(want) && std::isnan(got)) || want == got || std::fabs(want - got) <= 1e-6;
      if (!same && ++mismatches <= 5) {
        ADD_FAILURE() << "row " << r + 1 << " " << engine.outputs[o].name << ": fuzzylite " << want
                      << ", pfnav " << got;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, FuzzyliteOracle, ::testing::ValuesIn(models_and_examples()),
                         pfnav::testing::sanitized_param_name);

}  // namespace
}  // namespace pfnav::fuzzy
