// The Evaluator's validation: an Engine's names (operators, defuzzifiers, hedges, activations)
// resolved, its Function terms parsed, its rules compiled into propositions; every problem is
// reported at once, located (evaluator.cpp interprets what this compiled).

#include <algorithm>
#include <cmath>
#include <sstream>

#include "function_slot.hpp"
#include "name_table.hpp"
#include "pfnav/fuzzy/evaluator.hpp"

namespace pfnav::fuzzy {

namespace {

double fabs_fn(double v) {
  return std::fabs(v);
}

// Integral defuzzifiers cost one aggregated membership per sample: bound the work.
constexpr int kMaxResolution = 1000000;

}  // namespace

// The problems found while compiling, each at its place in the file.
struct Evaluator::Problems {
  const std::string& file;
  std::vector<Diagnostic> found;
  void add(SourcePosition at, std::string message) {
    found.push_back(Diagnostic{file, at, "fis", std::move(message), {}});
  }
};

void Evaluator::compile(const std::string& file) {
  Problems problems{file, {}};
  input_values_.assign(engine_.inputs.size(), kNaN);
  output_values_.assign(engine_.outputs.size(), kNaN);
  previous_values_.assign(engine_.outputs.size(), kNaN);
  activated_.resize(engine_.outputs.size());
  for (const auto& o : engine_.outputs) compile_output(o, problems);
  for (auto& v : engine_.inputs) bind_functions(v.terms, problems);
  for (auto& v : engine_.outputs) bind_functions(v.terms, problems);
  std::vector<std::size_t> consequents_per_output(engine_.outputs.size(), 0);
  for (const auto& block : engine_.rule_blocks)
    compile_block(block, consequents_per_output, problems);
  for (std::size_t o = 0; o < activated_.size(); ++o)
    activated_[o].reserve(consequents_per_output[o]);
  if (!problems.found.empty()) throw InputError(std::move(problems.found));
}

// An output's aggregation and defuzzifier, by name.
void Evaluator::compile_output(const OutputVariable& o, Problems& problems) {
  Norm n;
  if (!norm_from_name(o.aggregation, n) || (n != Norm::kNone && is_tnorm(n))) {
    problems.add(o.aggregation_at,
                 "output '" + o.name + "': unknown aggregation '" + o.aggregation + "'");
  }
  aggregation_.push_back(n);
  static const std::pair<const char*, Defuzz> kDefuzzifiers[] = {
      {"", Defuzz::kNone},
      {"Centroid", Defuzz::kCentroid},
      {"Bisector", Defuzz::kBisector},
      {"MeanOfMaximum", Defuzz::kMeanOfMaximum},
      {"SmallestOfMaximum", Defuzz::kSmallestOfMaximum},
      {"LargestOfMaximum", Defuzz::kLargestOfMaximum},
      {"WeightedAverage", Defuzz::kWeightedAverage},
      {"WeightedSum", Defuzz::kWeightedSum}};
  Defuzz kind = Defuzz::kNone;
  const bool known = detail::lookup_name(kDefuzzifiers, o.defuzzifier.kind, kind);
  defuzzifier_.push_back(kind);
  if (!known) {
    problems.add(o.defuzzifier_at,
                 "output '" + o.name + "': unknown defuzzifier '" + o.defuzzifier.kind + "'");
  }
  const auto& type = o.defuzzifier.type;
  weighted_type_.push_back(type == "TakagiSugeno" ? WeightedType::kTakagiSugeno
                           : type == "Tsukamoto"  ? WeightedType::kTsukamoto
                                                  : WeightedType::kAutomatic);
  if (type != "TakagiSugeno" && type != "Tsukamoto" && type != "Automatic") {
    problems.add(o.defuzzifier_at,
                 "output '" + o.name + "': unknown weighted defuzzifier type '" + type + "'");
  }
  if (o.defuzzifier.resolution < 1 || o.defuzzifier.resolution > kMaxResolution) {
    problems.add(o.defuzzifier_at, "output '" + o.name + "': defuzzifier resolution must be 1.." +
                                       std::to_string(kMaxResolution) + ", not " +
                                       std::to_string(o.defuzzifier.resolution));
  }
}

// Function terms: one muparser each, over x and every variable by name.
void Evaluator::bind_functions(std::vector<Term>& terms, Problems& problems) {
  for (auto& t : terms) {
    if (t.kind != TermKind::kFunction) continue;
    auto slot = std::make_unique<FunctionSlot>();
    try {
      slot->parser.DefineFun("fabs", fabs_fn);
      slot->parser.DefineVar("x", &function_x_);
      for (std::size_t i = 0; i < engine_.inputs.size(); ++i) {
        slot->parser.DefineVar(engine_.inputs[i].name, &input_values_[i]);
      }
      for (std::size_t i = 0; i < engine_.outputs.size(); ++i) {
        slot->parser.DefineVar(engine_.outputs[i].name, &output_values_[i]);
      }
      slot->parser.SetExpr(t.formula);
      slot->parser.Eval();  // parses now, so that errors surface here
    } catch (const mu::Parser::exception_type& e) {
      problems.add(t.position,
                   "term '" + t.name + "': bad formula '" + t.formula + "': " + e.GetMsg());
    }
    t.parameters.assign(1, static_cast<double>(functions_.size()));  // slot index
    functions_.push_back(std::move(slot));
  }
}

// A rule block's operators and activation, its rules' propositions with their hedges.
void Evaluator::compile_block(const RuleBlock& block,
                              std::vector<std::size_t>& consequents_per_output,
                              Problems& problems) {
  CompiledBlock cb{};
  // An unknown operator is one problem: the rules that use it add none of their own.
  bool known_conjunction = true, known_disjunction = true;
  if (!norm_from_name(block.conjunction, cb.conjunction) ||
      (cb.conjunction != Norm::kNone && !is_tnorm(cb.conjunction))) {
    known_conjunction = false;
    problems.add(block.conjunction_at, "rule block '" + block.name + "': unknown conjunction '" +
                                           block.conjunction + "'");
  }
  if (!norm_from_name(block.disjunction, cb.disjunction) || is_tnorm(cb.disjunction)) {
    known_disjunction = false;
    problems.add(block.disjunction_at, "rule block '" + block.name + "': unknown disjunction '" +
                                           block.disjunction + "'");
  }
  if (!norm_from_name(block.implication, cb.implication) ||
      (cb.implication != Norm::kNone && !is_tnorm(cb.implication)))
    problems.add(block.implication_at, "rule block '" + block.name + "': unknown implication '" +
                                           block.implication + "'");
  // fuzzylite's Engine::isReady: a block whose rules conclude on an output with an integral
  // defuzzifier needs an implication (without one every output is nan).
  const bool concludes_integral =
      std::any_of(block.rules.begin(), block.rules.end(), [&](const Rule& r) {
        return std::any_of(r.consequent.begin(), r.consequent.end(), [&](const Proposition& p) {
          const auto& kind = engine_.outputs[p.variable].defuzzifier.kind;
          return !kind.empty() && kind.rfind("Weighted", 0) != 0;
        });
      });
  if (block.enabled && concludes_integral && block.implication.empty() &&
      cb.implication == Norm::kNone)
    problems.add(block.position, "rule block '" + block.name +
                                     "' has no implication operator (its outputs are defuzzified "
                                     "by area: add 'implication: Minimum', say)");
  if (!parse_activation(block.activation, cb)) {
    problems.add(block.activation_at,
                 "rule block '" + block.name + "': bad activation '" + block.activation +
                     "' (General, First [n [threshold]], Last [n [threshold]], Highest [n], "
                     "Lowest [n], Proportional, Threshold [comparison] [value])");
  }
  blocks_.push_back(cb);
  rule_log_.emplace_back(block.rules.size(), 0.0);
  degrees_.resize(std::max(degrees_.size(), block.rules.size()));
  order_.reserve(degrees_.size());
  auto& ants = antecedents_.emplace_back();
  auto& cons = consequents_.emplace_back();
  const auto compile_prop = [&](const Proposition& p, const Rule& rule) {
    CompiledProposition c{p.variable, p.output, p.term, p.any, {}};
    for (const auto& h : p.hedges) {
      Hedge hedge;
      if (!hedge_from_name(h, hedge)) problems.add(rule.position, "unknown hedge '" + h + "'");
      c.hedges.push_back(hedge);
    }
    return c;
  };
  for (const auto& rule : block.rules) {
    auto& a = ants.emplace_back();
    for (const auto& node : rule.antecedent) {
      a.push_back(compile_prop(node.proposition, rule));
      if (node.kind == Expression::Kind::kAnd && cb.conjunction == Norm::kNone && known_conjunction)
        problems.add(rule.position,
                     "rule '" + rule.text + "' uses 'and' but the block has no conjunction");
      if (node.kind == Expression::Kind::kOr && cb.disjunction == Norm::kNone && known_disjunction)
        problems.add(rule.position,
                     "rule '" + rule.text + "' uses 'or' but the block has no disjunction");
    }
    auto& c = cons.emplace_back();
    for (const auto& p : rule.consequent) {
      c.push_back(compile_prop(p, rule));
      ++consequents_per_output[p.variable];
    }
  }
}

bool Evaluator::parse_activation(const std::string& text, CompiledBlock& cb) {
  std::istringstream words(text);
  std::string name;
  words >> name;
  static const std::pair<const char*, Activation> kNames[] = {
      {"", Activation::kGeneral},
      {"General", Activation::kGeneral},
      {"First", Activation::kFirst},
      {"Last", Activation::kLast},
      {"Highest", Activation::kHighest},
      {"Lowest", Activation::kLowest},
      {"Proportional", Activation::kProportional},
      {"Threshold", Activation::kThreshold}};
  if (!detail::lookup_name(kNames, name, cb.activation)) return false;
  std::vector<std::string> args;
  for (std::string w; words >> w;) args.push_back(w);
  const auto number = [&](std::size_t i, double& out) {
    char* end = nullptr;
    out = std::strtod(args[i].c_str(), &end);
    return end != args[i].c_str() && *end == '\0';
  };
  double v = 0;
  switch (cb.activation) {
    case Activation::kFirst:
    case Activation::kLast:
      if (args.size() > 2) return false;
      if (!args.empty()) {
        if (!number(0, v) || !(v >= 0 && v <= 1e9)) return false;  // a count of rules
        cb.count = static_cast<int>(v);
      }
      if (args.size() == 2 && !number(1, cb.threshold)) return false;
      return true;
    case Activation::kHighest:
    case Activation::kLowest:
      if (args.size() > 1) return false;
      if (args.size() == 1) {
        if (!number(0, v) || !(v >= 0 && v <= 1e9)) return false;
        cb.count = static_cast<int>(v);
      }
      return true;
    case Activation::kThreshold: {
      static const char* kComparisons[] = {"==", "!=", "<", "<=", ">", ">="};
      std::size_t k = 0;
      const auto* spelled =
          k < args.size() ? std::find(std::begin(kComparisons), std::end(kComparisons), args[k])
                          : std::end(kComparisons);
      if (spelled != std::end(kComparisons)) {
        cb.comparison = static_cast<Comparison>(spelled - std::begin(kComparisons));
        ++k;
      }
      if (k < args.size() && !number(k++, cb.threshold)) return false;
      return k == args.size();
    }
    default:
      return args.empty();
  }
}

}  // namespace pfnav::fuzzy
