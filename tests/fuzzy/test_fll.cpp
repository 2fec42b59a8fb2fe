#include <gtest/gtest.h>

#include <cmath>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"

namespace pfnav::fuzzy {
namespace {

const char* kDimmer = R"(Engine: SimpleDimmer
InputVariable: Ambient
  enabled: true
  range: 0.000 1.000
  term: DARK Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: BRIGHT Triangle 0.500 0.750 1.000
OutputVariable: Power
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: LOW Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: HIGH Triangle 0.500 0.750 1.000
RuleBlock:
  conjunction: none
  implication: Minimum
  activation: General
  rule: if Ambient is DARK then Power is HIGH
  rule: if Ambient is MEDIUM then Power is MEDIUM
  rule: if Ambient is BRIGHT then Power is LOW
)";

std::string error_of(const std::string& text) {
  try {
    Evaluator ev(read_fll(text, "m.fll"), "m.fll");
  } catch (const InputError& e) {
    return e.diagnostics().front().to_string();
  }
  return "accepted";
}

TEST(Fll, ReadsTheDimmer) {
  const auto e = read_fll(kDimmer, "dimmer.fll");
  EXPECT_EQ(e.name, "SimpleDimmer");
  ASSERT_EQ(e.inputs.size(), 1u);
  EXPECT_EQ(e.inputs[0].terms.size(), 3u);
  EXPECT_EQ(e.outputs[0].defuzzifier.kind, "Centroid");
  EXPECT_EQ(e.outputs[0].defuzzifier.resolution, 200);
  ASSERT_EQ(e.rule_blocks[0].rules.size(), 3u);
  EXPECT_EQ(e.rule_blocks[0].rules[2].consequent[0].term, 0u);
}

TEST(Fll, EvaluatesTheDimmer) {
  Evaluator ev(read_fll(kDimmer, "dimmer.fll"));
  ev.set_input(0, 0.25);  // fully DARK -> Power HIGH, centroid of the HIGH triangle = 0.75
  ev.process();
  EXPECT_NEAR(ev.output(0), 0.75, 1e-9);
  ev.set_input(0, 0.0);  // no term fires: default (nan)
  ev.process();
  EXPECT_TRUE(std::isnan(ev.output(0)));
}

TEST(Fll, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of("  enabled: true\n"),
            "m.fll:1:3: error: [fll] 'enabled' before any 'Engine:' section");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: 0 one\n"),
            "m.fll:3:12: error: [fll] expected a number, found 'one'");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: A Triangel 0 1 2\n"),
            "m.fll:3:11: error: [fll] unknown term type 'Triangel'");
  EXPECT_EQ(
      error_of("Engine: e\nInputVariable: x\n  term: A Triangle 0 1\n"),
      "m.fll:3:11: error: [fll] Triangle takes 3 parameters (and an optional height), found 2");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: A Triangle 0 1 2\nOutputVariable: y\n"
                     "  term: B Constant 1\nRuleBlock: r\n  rule: if z is A then y is B\n"),
            "m.fll:7:12: error: [fll] rule: unknown input variable 'z'");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: A Triangle 0 1 2\nOutputVariable: y\n"
                     "  term: B Constant 1\nRuleBlock: r\n  rule: if x is C then y is B\n"),
            "m.fll:7:17: error: [fll] rule: 'x' has no term 'C'");
  EXPECT_EQ(
      error_of("Engine: e\nInputVariable: x\n  term: A Triangle 0 1 2\nOutputVariable: y\n"
               "  defuzzifier: WeightedAverage TakagiSugeno\n  term: B Constant 1\nRuleBlock: r\n"
               "  rule: if x is A and x is A then y is B\n"),
      "m.fll:8:9: error: [fis] rule 'if x is A and x is A then y is B' uses 'and' but the block "
      "has no conjunction");
  EXPECT_EQ(error_of("Engine: e\n  frobnicate: yes\n"),
            "m.fll:2:3: error: [fll] unknown key 'frobnicate' here");
  EXPECT_EQ(error_of("Engine: e\nOutputVariable: y\n  defuzzifier: WeightedAverage Foo\n"),
            "m.fll:3:16: error: [fis] output 'y': unknown weighted defuzzifier type 'Foo'");
  EXPECT_NE(error_of("Engine: e\nOutputVariable: y\n  aggregation: Minimum\n")
                .find("m.fll:3:16: error: [fll] unknown aggregation 'Minimum' (an S-norm"),
            std::string::npos);
  EXPECT_EQ(error_of("Engine: e\nOutputVariable: y\n  defuzzifier: Centroid -400\n"),
            "m.fll:3:25: error: [fll] the defuzzifier's resolution is a whole number from 1 to "
            "1000000, not -400");
  EXPECT_EQ(error_of("Engine: e\nOutputVariable: y\n  defuzzifier: Frobnicator\n"),
            "m.fll:3:16: error: [fis] output 'y': unknown defuzzifier 'Frobnicator'");
  const std::string deep =
      "Engine: e\nInputVariable: x\n  term: A Triangle 0 1 2\nOutputVariable: y\n"
      "  term: B Constant 1\nRuleBlock: r\n  rule: if " +
      std::string(100, '(') + "x is A";
  EXPECT_EQ(error_of(deep), "m.fll:7:76: error: [fll] rule: parentheses nested deeper than 64");
}

// What fuzzylite would accept and then compute nonsense from (or what it reads as nothing):
// each a located error (issue 15, #13 and #14).
TEST(Fll, ModelsThatWouldComputeNothingAreRefused) {
  const std::string x = "Engine: e\nInputVariable: x\n  range: 0 1\n  term: A Triangle 0 0.5 1\n";
  const std::string y =
      "OutputVariable: y\n  range: 0 1\n  aggregation: Maximum\n"
      "  defuzzifier: Centroid 100\n  term: B Triangle 0 0.5 1\n";
  EXPECT_EQ(error_of(""),
            "m.fll:1:1: error: [fll] not a fuzzylite engine: no 'Engine:' line (the "
            "file is empty)");
  EXPECT_EQ(error_of(x), "m.fll:1:1: error: [fll] the engine has no output variable");
  // No implication: every output would be nan.
  EXPECT_EQ(error_of(x + y + "RuleBlock: r\n  rule: if x is A then y is B\n"),
            "m.fll:10:1: error: [fis] rule block 'r' has no implication operator (its outputs are "
            "defuzzified by area: add 'implication: Minimum', say)");
  const std::string ok =
      x + y + "RuleBlock: r\n  implication: Minimum\n  rule: if x is A then y is B\n";
  EXPECT_EQ(error_of(ok), "accepted");
  // CR-only line ends (classic Mac) read as lines, not as one empty engine.
  std::string cr = ok;
  for (auto& c : cr)
    if (c == '\n') c = '\r';
  EXPECT_EQ(error_of(cr), "accepted");
  EXPECT_EQ(read_fll(cr, "cr.fll").inputs.size(), 1u);
  // Values that are not numbers a model can use.
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: nan 1\n"),
            "m.fll:3:10: error: [fll] expected a finite number, found 'nan'");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: 1 1\n"),
            "m.fll:3:12: error: [fll] the range's maximum must be greater than its minimum (1)");
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  term: A Triangle 0 inf 1\n"),
            "m.fll:3:22: error: [fll] a term's parameters are finite numbers, not inf");
  EXPECT_EQ(
      error_of(x + y +
               "RuleBlock: r\n  implication: Minimum\n  rule: if x is A then y is B with -0.5\n"),
      "m.fll:12:36: error: [fll] rule: a rule's weight is a number from 0 to 1, not '-0.5'");
  // One misspelt operator is one error, where it is (it was 73 lines, none placed).
  std::string rules;
  for (int i = 0; i < 20; ++i) rules += "  rule: if x is A and x is A then y is B\n";
  EXPECT_EQ(
      error_of(x + y + "RuleBlock: r\n  conjunction: Minimumm\n  implication: Minimum\n" + rules),
      "m.fll:11:16: error: [fll] unknown conjunction 'Minimumm' (a T-norm: Minimum, "
      "AlgebraicProduct, BoundedDifference, DrasticProduct, EinsteinProduct, "
      "HamacherProduct, NilpotentMinimum, or none)");
  // Binary garbage is escaped, not echoed.
  EXPECT_EQ(error_of("Engine: e\nInputVariable: x\n  range: \x1b[2J 1\n"),
            "m.fll:3:10: error: [fll] expected a number, found '\\x1B[2J'");
}

class FllExample : public ::testing::TestWithParam<std::string> {};

// FLL is the canonical text: the writer reproduces fuzzylite's own export of every example byte
// for byte, and write → read → write is stable.
TEST_P(FllExample, WriterReproducesTheFile) {
  const auto path = (pfnav::testing::fuzzylite_examples() / GetParam()).string();
  std::string text = read_text_file(path);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto written = write_fll(read_fll(text, path));
  EXPECT_EQ(written, text + "\n");
  EXPECT_EQ(write_fll(read_fll(written, "again.fll")), written);
}

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, FllExample,
                         ::testing::ValuesIn(pfnav::testing::fuzzylite_example_models(false)),
                         pfnav::testing::sanitized_param_name);

TEST(Fll, WriterKeepsValuesThatThreeDecimalsWouldChange) {
  auto e = read_fll(kDimmer, "dimmer.fll");
  e.inputs[0].terms[0].parameters[1] = 0.123456789;
  const auto text = write_fll(e);
  EXPECT_NE(text.find("term: DARK Triangle 0.000 0.123456789 0.500"), std::string::npos) << text;
  EXPECT_EQ(read_fll(text, "x.fll").inputs[0].terms[0].parameters[1], 0.123456789);
}

}  // namespace
}  // namespace pfnav::fuzzy
