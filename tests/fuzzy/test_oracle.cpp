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

class FuzzyliteOracle : public ::testing::TestWithParam<std::string> {};

// Evaluates the FLL file with pfnav and with the fuzzylite CLI on 1000 seeded random inputs
// over each input's range, in order, and counts the output cells that differ by more than 1e-6.
void expect_agreement_with_cli(const std::string& fll) {
  ASSERT_EQ(std::system("command -v fuzzylite >/dev/null"), 0)
      << "the fuzzylite CLI is needed (scripts/setup)";
  Evaluator ev(read_fll(read_text_file(fll), fll), fll);
  const auto& engine = ev.engine();
  std::mt19937_64 rng(20261212);
  std::ostringstream inputs;
  for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
    inputs << (i ? " " : "") << engine.inputs[i].name;
  }
  inputs << "\n";
  for (int r = 0; r < 1000; ++r) {
    for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
      const auto& v = engine.inputs[i];
      std::uniform_real_distribution<double> d(v.minimum, v.maximum);
      inputs << (i ? " " : "") << format_fld_value(std::round(d(rng) * 1e9) / 1e9);
    }
    inputs << "\n";
  }
  static int calls = 0;
  const std::string stem =
      ::testing::TempDir() + "/oracle_" + std::to_string(getpid()) + "_" + std::to_string(++calls);
  std::ofstream(stem + ".in.fld") << inputs.str();
  const std::string cmd = "fuzzylite -i '" + fll + "' -of fld -d " + stem + ".in.fld -o " + stem +
                          ".out.fld -decimals 9 -dheader true -dinputs true >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto expected = read_fld(read_text_file(stem + ".out.fld"), stem + ".out.fld");
  ASSERT_EQ(expected.rows.size(), 1000u);
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < expected.rows.size(); ++r) {
    for (std::size_t i = 0; i < engine.inputs.size(); ++i) ev.set_input(i, expected.rows[r][i]);
    ev.process();
    for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
      const double want = expected.rows[r][engine.inputs.size() + o], got = ev.output(o);
      const bool same =
          (std::isnan(want) && std::isnan(got)) || want == got || std::fabs(want - got) <= 1e-6;
      if (!same && ++mismatches <= 5) {
        ADD_FAILURE() << fll << " row " << r + 1 << " " << engine.outputs[o].name << ": fuzzylite "
                      << want << ", pfnav " << got;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << fll;
}

TEST_P(FuzzyliteOracle, AgreesOnRandomInputs) {
  expect_agreement_with_cli((pfnav::testing::fuzzylite_examples() / GetParam()).string());
}

// Every activation method, on the 36-rule wall follower (its action output is Mamdani, its walk
// output Takagi–Sugeno) and on a Mamdani example with chained rules.
TEST(FuzzyliteActivation, EveryMethodAgreesWithTheCli) {
  const std::vector<std::string> bases = {
      std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll",
      (pfnav::testing::fuzzylite_examples() / "mamdani/ObstacleAvoidance.fll").string()};
  const std::vector<std::string> methods = {
      "First",           "First 3 0.2",      "Last",     "Last 2 0.0",   "Highest 1",
      "Highest 3",       "Lowest 1",         "Lowest 2", "Proportional", "Threshold >= 0.3",
      "Threshold < 0.5", "Threshold != 0.25"};
  for (const auto& base : bases) {
    const std::string text = read_text_file(base);
    for (const auto& method : methods) {
      const auto at = text.find("activation: General");
      ASSERT_NE(at, std::string::npos) << base;
      std::string variant = text;
      variant.replace(at, std::string("activation: General").size(), "activation: " + method);
      const std::string path =
          ::testing::TempDir() + "/activation_" + std::to_string(getpid()) + ".fll";
      std::ofstream(path) << variant;
      SCOPED_TRACE(method);
      expect_agreement_with_cli(path);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, FuzzyliteOracle,
                         ::testing::ValuesIn(pfnav::testing::fis_models(false)),
                         pfnav::testing::sanitized_param_name);

}  // namespace
}  // namespace pfnav::fuzzy
