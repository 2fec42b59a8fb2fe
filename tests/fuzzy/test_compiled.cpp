// The compiled evaluator against the reference interpreter: on every example and model, on
// inputs that hug the terms' breakpoints (where tolerant comparisons decide), random ones,
// out-of-range and NaN inputs, both semantics; and which models take the fast path.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "support/fuzzylite_examples.hpp"
#include "support/param_names.hpp"

namespace pfnav::fuzzy {
namespace {

std::string model_path(const std::string& name) {
  return std::filesystem::path(name).is_absolute()
             ? name
             : (pfnav::testing::fuzzylite_examples() / name).string();
}

// Values of one input worth testing: each term parameter and points within and just beyond
// fuzzylite's tolerance of it, the range ends and beyond, NaN, then random ones.
std::vector<double> probe_values(const InputVariable& v, std::mt19937_64& rng) {
  std::vector<double> out;
  for (const auto& t : v.terms) {
    for (double p : t.parameters) {
      for (double d : {0.0, 5e-7, -5e-7, 1e-6, -1e-6, 2e-6, -2e-6, 1e-3, -1e-3})
        out.push_back(p + d);
    }
  }
  const double lo = std::isfinite(v.minimum) ? v.minimum : -100,
               hi = std::isfinite(v.maximum) ? v.maximum : 100;
  for (double x : {lo, hi, lo - 1, hi + 1, 0.5 * (lo + hi)}) out.push_back(x);
  out.push_back(kNaN);
  std::uniform_real_distribution<double> d(lo, hi);
  for (int i = 0; i < 200; ++i) out.push_back(d(rng));
  return out;
}

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b ||
         std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a));
}

void expect_same_as_reference(const std::string& name, WeightedSemantics semantics) {
  const auto path = model_path(name);
  const auto engine = read_fll_file(path);
  Evaluator fast(engine, path, semantics, Execution::kCompiled);
  Evaluator reference(engine, path, semantics, Execution::kReference);
  std::mt19937_64 rng(7);
  std::vector<std::vector<double>> probes;
  for (const auto& v : engine.inputs) probes.push_back(probe_values(v, rng));
  std::size_t rows = 0;
  for (const auto& p : probes) rows = std::max(rows, p.size());
  rows = std::max<std::size_t>(rows * 4, 2000);
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
      // Input i walks its probes in order while the others are drawn at random from theirs.
      const auto& p = probes[i];
      const double x = r % engine.inputs.size() == i ? p[(r / engine.inputs.size()) % p.size()]
                                                     : p[rng() % p.size()];
      fast.set_input(i, x);
      reference.set_input(i, x);
    }
    fast.process();
    reference.process();
    for (std::size_t b = 0; b < engine.rule_blocks.size(); ++b) {
      for (std::size_t k = 0; k < engine.rule_blocks[b].rules.size(); ++k) {
        // A rule that does not fire may be 0 on one side and NaN on the other (a NaN input
        // next to a zero degree: the compiled grid skips the cell).
        const double x = fast.rule_activation(b, k), y = reference.rule_activation(b, k);
        const bool quiet = !(x >= kTolerance) && !(y >= kTolerance);
        if (!quiet && !same(x, y) && ++mismatches <= 5) {
          ADD_FAILURE() << name << " row " << r << " rule " << b << "." << k << ": compiled " << x
                        << ", reference " << y;
        }
      }
    }
    for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
      if (!same(fast.output(o), reference.output(o)) && ++mismatches <= 5) {
        ADD_FAILURE() << name << " row " << r << " output " << engine.outputs[o].name
                      << ": compiled " << fast.output(o) << ", reference " << reference.output(o);
      }
      for (std::size_t t = 0; t < engine.outputs[o].terms.size(); ++t) {
        if (!same(fast.term_activation(o, t), reference.term_activation(o, t)) &&
            ++mismatches <= 5) {
          ADD_FAILURE() << name << " row " << r << " activation of " << engine.outputs[o].name
                        << "." << engine.outputs[o].terms[t].name << ": compiled "
                        << fast.term_activation(o, t) << ", reference "
                        << reference.term_activation(o, t);
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << "of " << rows << " rows";
}

class CompiledEvaluator : public ::testing::TestWithParam<std::string> {};

TEST_P(CompiledEvaluator, AgreesWithTheReferenceEvaluator) {
  expect_same_as_reference(GetParam(), WeightedSemantics::kPerRule);
}

TEST_P(CompiledEvaluator, AgreesWithTheReferenceUnderThePapersSemantics) {
  const auto path = model_path(GetParam());
  Evaluator probe(read_fll_file(path), path, WeightedSemantics::kPerTerm);
  if (!probe.compiled()) GTEST_SKIP() << probe.fast_path_note();
  expect_same_as_reference(GetParam(), WeightedSemantics::kPerTerm);
}

TEST_P(CompiledEvaluator, BatchEqualsOneRowAtATime) {
  const auto path = model_path(GetParam());
  const auto engine = read_fll_file(path);
  Evaluator a(engine, path), b(engine, path);
  // More rows than one batch chunk, some NaN and some out of range.
  const std::size_t n_in = engine.inputs.size(), n_out = engine.outputs.size(), rows = 300;
  std::mt19937_64 rng(3);
  std::vector<double> in(rows * n_in), out(rows * n_out);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < n_in; ++i) {
      const auto& v = engine.inputs[i];
      std::uniform_real_distribution<double> d(std::isfinite(v.minimum) ? v.minimum : -1,
                                               std::isfinite(v.maximum) ? v.maximum : 1);
      in[r * n_in + i] = r % 37 == 5 ? kNaN : r % 41 == 7 ? v.maximum + 1 : d(rng);
    }
  }
  a.process_batch(in.data(), rows, out.data());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < n_in; ++i) b.set_input(i, in[r * n_in + i]);
    b.process();
    for (std::size_t o = 0; o < n_out; ++o) EXPECT_TRUE(same(out[r * n_out + o], b.output(o))) << r;
  }
  // Afterwards the evaluator stands where one-row-at-a-time left it.
  for (std::size_t k = 0; !engine.rule_blocks.empty() && k < engine.rule_blocks[0].rules.size();
       ++k)
    EXPECT_TRUE(same(a.rule_activation(0, k), b.rule_activation(0, k)));
  for (std::size_t o = 0; o < n_out; ++o) {
    EXPECT_TRUE(same(a.output(o), b.output(o)));
    for (std::size_t t = 0; t < engine.outputs[o].terms.size(); ++t)
      EXPECT_TRUE(same(a.term_activation(o, t), b.term_activation(o, t)));
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, CompiledEvaluator,
                         ::testing::ValuesIn(pfnav::testing::fis_models(false)),
                         pfnav::testing::sanitized_param_name);

// The models the speed targets name take the fast path (a regression would fall back silently).
TEST(CompiledEvaluator, TakesTheFastPathOnTheBenchmarkedModels) {
  const std::vector<std::string> names = {
      "mamdani/SimpleDimmer.fll", "mamdani/ObstacleAvoidance.fll",
      "takagi-sugeno/ObstacleAvoidance.fll",
      std::string(PFNAV_SOURCE_DIR) + "/models/wall-follower.fll"};
  for (const auto& name : names) {
    const auto path = model_path(name);
    Evaluator ev(read_fll_file(path), path);
    EXPECT_TRUE(ev.compiled()) << name << ": " << ev.fast_path_note();
  }
}

TEST(CompiledEvaluator, SaysWhyAModelIsInterpreted) {
  const auto engine = read_fll(R"(Engine: chained
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  term: low Ramp 1 0
RuleBlock:
  implication: Minimum
  activation: Highest 1
  rule: if x is low then y is low
)");
  Evaluator ev(engine);
  EXPECT_FALSE(ev.compiled());
  EXPECT_NE(ev.fast_path_note().find("Highest"), std::string::npos) << ev.fast_path_note();
}

}  // namespace
}  // namespace pfnav::fuzzy
