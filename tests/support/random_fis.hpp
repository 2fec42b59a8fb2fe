#pragma once
// Seeded random fuzzy inference systems, written as FLL text that fuzzylite 6 accepts: every term
// kind, hedge, T-norm, S-norm, activation method and defuzzifier fuzzylite 6 has; Mamdani,
// Takagi–Sugeno and Tsukamoto outputs; chained outputs (an output's activation read in a later
// rule's antecedent); several rule blocks; lock-range, lock-previous, defaults, disabled parts.
// The conformance test compares pfnav with the fuzzylite CLI on them; the text is independent of
// pfnav's FLL writer, so a misreading shared by pfnav's reader and writer cannot hide.

#include <cstdint>
#include <string>
#include <vector>

namespace pfnav::testing {

struct RandomFis {
  std::string fll;
  std::vector<std::string> inputs;                // names, in order
  std::vector<std::pair<double, double>> ranges;  // of each input
  std::vector<std::vector<double>> rows;          // input rows to evaluate, in order
};

// The same seed gives the same engine and rows (raw mt19937_64 bits, no distribution objects).
// With `fast_path`, only engines the compiled evaluator takes (General activation, no Function
// or Linear inputs, no chained outputs, degrees within [0, 1], Maximum aggregation of integral
// outputs, one implication), often with a block that is a full table over some inputs.
RandomFis random_fis(std::uint64_t seed, bool fast_path = false, std::size_t rows = 300);

}  // namespace pfnav::testing
