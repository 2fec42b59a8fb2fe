#pragma once
// A fuzzy inference system as a plain model (what an FLL file says), before compilation.

#include <limits>
#include <string>
#include <vector>

#include "pfnav/common/diagnostic.hpp"

namespace pfnav::fuzzy {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class TermKind {
  kTriangle,
  kTrapezoid,
  kRectangle,
  kRamp,
  kGaussian,
  kGaussianProduct,
  kBell,
  kSigmoid,
  kSigmoidDifference,
  kSigmoidProduct,
  kPiShape,
  kSShape,
  kZShape,
  kCosine,
  kConcave,
  kSpike,
  kBinary,  // start direction: 1 from start on towards direction (fuzzylite 6)
  kDiscrete,
  kConstant,
  kLinear,
  kFunction
};

struct Term {
  std::string name;
  TermKind kind = TermKind::kTriangle;
  std::vector<double> parameters;  // as in FLL, without the optional height
  double height = 1.0;
  std::string formula;  // Function
  SourcePosition position;
};

// What inputs and outputs share.
struct Variable {
  std::string name, description;
  bool enabled = true;
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  bool lock_range = false;
  std::vector<Term> terms;
  SourcePosition position;  // of its section's first line (0: unknown, a model built in code)
};

struct InputVariable : Variable {};

// "none" is the empty string for norms and the implication.
struct Defuzzifier {
  std::string kind;  // Centroid, Bisector, SmallestOfMaximum, ..., WeightedAverage, WeightedSum
  int resolution = 100;
  std::string type =
      "Automatic";  // WeightedAverage/WeightedSum: TakagiSugeno, Tsukamoto, Automatic
};

struct OutputVariable : Variable {
  std::string aggregation;
  Defuzzifier defuzzifier;
  double default_value = kNaN;
  bool lock_previous = false;
  SourcePosition aggregation_at, defuzzifier_at;  // where the file set them
};

// A proposition "variable is [hedges] term"; variable indices count inputs first, then outputs.
struct Proposition {
  std::size_t variable = 0;
  bool output = false;
  std::vector<std::string> hedges;  // as written, applied right to left
  std::size_t term = 0;             // unused for the hedge "any"
  bool any = false;
};

// The antecedent as a tree in a flat array: a leaf holds a proposition, an inner node an
// operator over its two children.
struct Expression {
  enum class Kind { kProposition, kAnd, kOr } kind = Kind::kProposition;
  Proposition proposition;
  int left = -1, right = -1;
};

struct Rule {
  std::string text;
  std::vector<Expression> antecedent;  // root is the last element
  std::vector<Proposition> consequent;
  double weight = 1.0;
  SourcePosition position;
};

struct RuleBlock {
  std::string name, description;
  bool enabled = true;
  std::string conjunction, disjunction, implication;
  std::string activation = "General";
  std::vector<Rule> rules;
  SourcePosition position, conjunction_at, disjunction_at, implication_at, activation_at;
};

struct Engine {
  std::string name, description;
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<RuleBlock> rule_blocks;
};

// The FLL name of a term kind, and back (nullopt-like: false when unknown).
const char* term_kind_name(TermKind kind);
bool term_kind_from_name(const std::string& name, TermKind& kind);
// Number of parameters a kind takes (-1: any count, as Discrete and Linear).
int term_parameter_count(TermKind kind);

}  // namespace pfnav::fuzzy
