// Conformance with fuzzylite 6: every bundled example that ships an .fld reference table is
// evaluated row by row, in order (lock-previous depends on history), and must match every
// output column within 1e-6.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"

namespace pfnav::fuzzy {
namespace {

class FuzzyliteExample : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzyliteExample, MatchesItsReferenceTable) {
  const std::filesystem::path fll = pfnav::testing::fuzzylite_examples() / GetParam();
  auto fld_path = fll;
  fld_path.replace_extension(".fld");
  Evaluator ev(read_fll(read_text_file(fll.string()), fll.string()), fll.string());
  const auto table = read_fld(read_text_file(fld_path.string()), fld_path.string());
  std::vector<std::pair<std::size_t, std::size_t>> inputs, outputs;  // column -> variable
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (auto i = ev.find_input(table.header[c]))
      inputs.push_back({c, *i});
    else if (auto o = ev.find_output(table.header[c]))
      outputs.push_back({c, *o});
  }
  ASSERT_FALSE(outputs.empty());
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    for (auto [c, i] : inputs) ev.set_input(i, row[c]);
    ev.process();
    for (auto [c, o] : outputs) {
      const double expected = row[c], got = ev.output(o);
      const bool same = (std::isnan(expected) && std::isnan(got)) || expected == got ||
                        std::fabs(expected - got) <= 1e-6;
      if (!same && ++mismatches <= 5) {
        ADD_FAILURE() << GetParam() << " row " << r + 1 << " " << table.header[c] << ": expected "
                      << expected << ", got " << got;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << "of " << table.rows.size() << " rows";
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, FuzzyliteExample,
                         ::testing::ValuesIn(pfnav::testing::fis_models(true)),
                         pfnav::testing::sanitized_param_name);

}  // namespace
}  // namespace pfnav::fuzzy
