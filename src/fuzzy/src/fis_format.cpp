// MATLAB's Fuzzy Logic Toolbox .fis files, read and written as fuzzylite 6 does (its importer and
// exporter are the reference: the examples' .fis files are its exports of their .fll twins).
// FIS keeps one set of operators for the whole engine and no per-output resolution, locks or
// descriptions; what it cannot carry is lost, as in fuzzylite (docs/fis-design.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fll_grammar.hpp"
#include "number_format.hpp"
#include "pfnav/fuzzy/formats.hpp"
#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy {

namespace {

using detail::format_number;
using detail::trim;

struct Names {
  const char* fll;
  const char* fis;
};
constexpr Names kNorms[] = {{"Minimum", "min"},
                            {"AlgebraicProduct", "prod"},
                            {"BoundedDifference", "bounded_difference"},
                            {"DrasticProduct", "drastic_product"},
                            {"EinsteinProduct", "einstein_product"},
                            {"HamacherProduct", "hamacher_product"},
                            {"NilpotentMinimum", "nilpotent_minimum"},
                            {"Maximum", "max"},
                            {"AlgebraicSum", "probor"},
                            {"BoundedSum", "bounded_sum"},
                            {"NormalizedSum", "normalized_sum"},
                            {"DrasticSum", "drastic_sum"},
                            {"EinsteinSum", "einstein_sum"},
                            {"HamacherSum", "hamacher_sum"},
                            {"NilpotentMaximum", "nilpotent_maximum"},
                            {"UnboundedSum", "sum"}};
constexpr Names kDefuzzifiers[] = {{"Centroid", "centroid"},     {"Bisector", "bisector"},
                                   {"LargestOfMaximum", "lom"},  {"MeanOfMaximum", "mom"},
                                   {"SmallestOfMaximum", "som"}, {"WeightedAverage", "wtaver"},
                                   {"WeightedSum", "wtsum"}};
constexpr Names kTerms[] = {{"Concave", "concavemf"},
                            {"Constant", "constant"},
                            {"Cosine", "cosinemf"},
                            {"Discrete", "discretemf"},
                            {"Function", "function"},
                            {"Bell", "gbellmf"},
                            {"Gaussian", "gaussmf"},
                            {"GaussianProduct", "gauss2mf"},
                            {"Linear", "linear"},
                            {"PiShape", "pimf"},
                            {"Ramp", "rampmf"},
                            {"Rectangle", "rectmf"},
                            {"SShape", "smf"},
                            {"Sigmoid", "sigmf"},
                            {"SigmoidDifference", "dsigmf"},
                            {"SigmoidProduct", "psigmf"},
                            {"Spike", "spikemf"},
                            {"Trapezoid", "trapmf"},
                            {"Triangle", "trimf"},
                            {"ZShape", "zmf"}};

// A name in one column from the other; unknown names pass through, as in fuzzylite.
template <std::size_t N>
std::string to_fis(const Names (&table)[N], const std::string& fll) {
  for (const auto& n : table) {
    if (fll == n.fll) return n.fis;
  }
  return fll;
}
template <std::size_t N>
std::string from_fis(const Names (&table)[N], const std::string& fis) {
  for (const auto& n : table) {
    if (fis == n.fis) return n.fll;
  }
  return fis;
}

// FIS orders some parameters differently from FLL: index i of the FIS list is FLL's order[i].
std::vector<int> fis_order(TermKind kind) {
  switch (kind) {
    case TermKind::kBell:
      return {1, 2, 0};  // [width slope center]
    case TermKind::kGaussian:
      return {1, 0};  // [sigma mean]
    case TermKind::kGaussianProduct:
      return {1, 0, 3, 2};
    case TermKind::kSigmoid:
      return {1, 0};  // [slope inflection]
    case TermKind::kSigmoidDifference:
    case TermKind::kSigmoidProduct:
      return {1, 0, 2, 3};  // [rising left falling right]
    default:
      return {};
  }
}

bool is_integral(const std::string& d) {
  return d == "Centroid" || d == "Bisector" || d == "MeanOfMaximum" || d == "SmallestOfMaximum" ||
         d == "LargestOfMaximum";
}
bool is_monotonic(TermKind k) {
  return k == TermKind::kConcave || k == TermKind::kRamp || k == TermKind::kSigmoid ||
         k == TermKind::kSShape || k == TermKind::kZShape;
}
bool is_sugeno(TermKind k) {
  return k == TermKind::kConstant || k == TermKind::kLinear || k == TermKind::kFunction;
}

}  // namespace

std::string engine_type(const Engine& e) {
  if (e.outputs.empty()) return "unknown";
  const auto all = [&](auto predicate) {
    return std::all_of(e.outputs.begin(), e.outputs.end(), predicate);
  };
  if (all([](const OutputVariable& o) { return is_integral(o.defuzzifier.kind); }))
    return "mamdani";  // Larsen (product implication) is written as mamdani too
  const auto weighted = [](const OutputVariable& o, const char* type) {
    return (o.defuzzifier.kind == "WeightedAverage" || o.defuzzifier.kind == "WeightedSum") &&
           (o.defuzzifier.type == "Automatic" || o.defuzzifier.type == type);
  };
  if (all([&](const OutputVariable& o) {
        return weighted(o, "TakagiSugeno") &&
               std::all_of(o.terms.begin(), o.terms.end(),
                           [](const Term& t) { return is_sugeno(t.kind); });
      }))
    return "sugeno";
  if (all([&](const OutputVariable& o) {
        return weighted(o, "Tsukamoto") &&
               std::all_of(o.terms.begin(), o.terms.end(),
                           [](const Term& t) { return is_monotonic(t.kind); });
      }))
    return "tsukamoto";
  if (all([](const OutputVariable& o) { return o.defuzzifier.kind.rfind("Weighted", 0) == 0; }))
    return "inverse tsukamoto";
  if (all([](const OutputVariable& o) { return !o.defuzzifier.kind.empty(); })) return "hybrid";
  return "unknown";
}

namespace {

std::string fis_term(const Term& t) {
  std::ostringstream o;
  o << "'" << to_fis(kTerms, term_kind_name(t.kind)) << "',[";
  if (t.kind == TermKind::kFunction) {
    o << t.formula;
  } else {
    const auto order = fis_order(t.kind);
    for (std::size_t i = 0; i < t.parameters.size(); ++i) {
      const std::size_t k = order.empty() ? i : static_cast<std::size_t>(order[i]);
      o << (i ? " " : "") << format_number(t.parameters[k]);
    }
  }
  o << "]";
  return o.str();
}

// One code per variable: the term's index from 1 (0: not mentioned), negative for "not",
// plus a fraction for a hedge (.01 seldom, .05 somewhat, .2 very, .3 extremely, .99 any).
std::string fis_codes(const std::vector<Proposition>& props, std::size_t variables, bool output,
                      const std::string& rule) {
  std::ostringstream o;
  for (std::size_t v = 0; v < variables; ++v) {
    double code = 0.0;
    bool negated = false;
    for (const auto& p : props) {
      if (p.output != output || p.variable != v) continue;
      code = p.any ? 0.0 : static_cast<double>(p.term + 1);
      for (const auto& h : p.hedges) {
        if (h == "not")
          negated = !negated;
        else if (h == "extremely")
          code += 0.3;
        else if (h == "very")
          code += 0.2;
        else if (h == "somewhat")
          code += 0.05;
        else if (h == "seldom")
          code += 0.01;
        else
          throw InputError(Diagnostic{
              "", {}, "fis", "rule '" + rule + "': FIS has no code for the hedge '" + h + "'", {}});
      }
      if (p.any) code += 0.99;
      break;
    }
    char text[32];  // always three decimals: 2.4, not 2.4000000000000004
    std::snprintf(text, sizeof text, "%.3f", code);
    o << (negated ? "-" : "") << text << " ";
  }
  return o.str();
}

void collect_breadth_first(const Rule& rule, std::vector<Proposition>& props,
                           std::vector<Expression::Kind>& connectors) {
  std::vector<int> queue{static_cast<int>(rule.antecedent.size()) - 1};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const auto& e = rule.antecedent[static_cast<std::size_t>(queue[i])];
    if (e.kind == Expression::Kind::kProposition) {
      props.push_back(e.proposition);
    } else {
      connectors.push_back(e.kind);
      queue.push_back(e.left);
      queue.push_back(e.right);
    }
  }
}

}  // namespace

std::string write_fis(const Engine& e) {
  std::ostringstream o;
  o << "#Code automatically generated with fuzzylite 6.0.\n\n[System]\n";
  o << "Name='" << e.name << "'\n";
  o << "Type='" << engine_type(e) << "'\n";
  o << "Version=6.0\n";
  o << "NumInputs=" << e.inputs.size() << "\n";
  o << "NumOutputs=" << e.outputs.size() << "\n";
  std::size_t rules = 0;
  std::string conjunction, disjunction, implication;
  for (const auto& b : e.rule_blocks) {
    rules += b.rules.size();
    if (conjunction.empty()) conjunction = b.conjunction;
    if (disjunction.empty()) disjunction = b.disjunction;
    if (implication.empty()) implication = b.implication;
  }
  o << "NumRules=" << rules << "\n";
  // With none anywhere, fuzzylite writes MATLAB's defaults.
  const auto or_default = [](const std::string& fll, const char* fallback) {
    return fll.empty() ? std::string(fallback) : to_fis(kNorms, fll);
  };
  o << "AndMethod='" << or_default(conjunction, "min") << "'\n";
  o << "OrMethod='" << or_default(disjunction, "max") << "'\n";
  o << "ImpMethod='" << or_default(implication, "min") << "'\n";
  std::string aggregation, defuzzifier;
  for (const auto& v : e.outputs) {
    if (aggregation.empty()) aggregation = v.aggregation;
    if (defuzzifier.empty()) defuzzifier = v.defuzzifier.kind;
  }
  o << "AggMethod='" << or_default(aggregation, "max") << "'\n";
  o << "DefuzzMethod='" << to_fis(kDefuzzifiers, defuzzifier) << "'\n\n";
  const auto variable = [&](const char* section, std::size_t i, const Variable& v) {
    o << "[" << section << i + 1 << "]\n";
    o << "Name='" << v.name << "'\n";
    o << "Range=[" << format_number(v.minimum) << " " << format_number(v.maximum) << "]\n";
    o << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t)
      o << "MF" << t + 1 << "='" << v.terms[t].name << "':" << fis_term(v.terms[t]) << "\n";
    o << "\n";
  };
  for (std::size_t i = 0; i < e.inputs.size(); ++i) variable("Input", i, e.inputs[i]);
  for (std::size_t i = 0; i < e.outputs.size(); ++i) variable("Output", i, e.outputs[i]);
  o << "[Rules]\n";
  for (const auto& b : e.rule_blocks) {
    if (e.rule_blocks.size() > 1) o << "# RuleBlock " << b.name << "\n";
    for (const auto& r : b.rules) {
      std::vector<Proposition> props;
      std::vector<Expression::Kind> connectors;
      collect_breadth_first(r, props, connectors);
      if (std::adjacent_find(connectors.begin(), connectors.end(), std::not_equal_to<>()) !=
          connectors.end()) {
        throw InputError(
            Diagnostic{"",
                       r.position,
                       "fis",
                       "rule '" + r.text + "' mixes 'and' and 'or': a FIS rule has one connector",
                       {}});
      }
      o << fis_codes(props, e.inputs.size(), false, r.text) << ", "
        << fis_codes(r.consequent, e.outputs.size(), true, r.text) << "(" << format_number(r.weight)
        << ") : "
        << (!connectors.empty() && connectors.front() == Expression::Kind::kOr ? "2" : "1") << "\n";
    }
  }
  return o.str();
}

namespace {

class FisReader {
 public:
  FisReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  Engine read() {
    std::istringstream lines{std::string(text_)};
    std::string raw;
    int line_no = 0;
    RuleBlock* block = nullptr;
    while (std::getline(lines, raw)) {
      ++line_no;
      std::string line = detail::strip_comments(raw);
      if (line.empty() || line[0] == '%') continue;
      line.erase(std::remove(line.begin(), line.end(), '\''), line.end());
      if (line.rfind("[System]", 0) == 0) {
        section_ = Section::kSystem;
        system_at_ = {line_no, 1};
      } else if (line.rfind("[Input", 0) == 0) {
        section_ = Section::kInput;
        engine_.inputs.emplace_back();
      } else if (line.rfind("[Output", 0) == 0) {
        section_ = Section::kOutput;
        engine_.outputs.emplace_back();
      } else if (line.rfind("[Rules]", 0) == 0) {
        section_ = Section::kRules;
        block = &engine_.rule_blocks.emplace_back();
        block->position = {line_no, 1};
      } else if (section_ == Section::kNone) {
        fail(line_no, "line '" + line + "' is in no section ([System], [InputN], ...)");
      } else if (section_ == Section::kRules) {
        rule_lines_.push_back({line, line_no});
      } else {
        property(line, line_no);
      }
    }
    if (!block) {
      block = &engine_.rule_blocks.emplace_back();
      block->position = system_at_;
    }
    configure(*block);
    for (const auto& [text, at] : rule_lines_) block->rules.push_back(rule(text, at));
    return std::move(engine_);
  }

 private:
  enum class Section { kNone, kSystem, kInput, kOutput, kRules };

  [[noreturn]] void fail(int line, const std::string& message) {
    throw InputError(Diagnostic{file_, {line, 1}, "fis", message, {}});
  }
  double number(const std::string& w, int line) {
    const auto v = detail::parse_number(trim(w));
    if (!v) fail(line, "expected a number, found '" + trim(w) + "'");
    return *v;
  }

  void property(const std::string& line, int at) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) fail(at, "expected 'key=value', found '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (section_ == Section::kSystem) {
      if (key == "Name")
        engine_.name = value;
      else if (key == "AndMethod")
        and_ = value, and_at_ = {at, 1};
      else if (key == "OrMethod")
        or_ = value, or_at_ = {at, 1};
      else if (key == "ImpMethod")
        imp_ = value, imp_at_ = {at, 1};
      else if (key == "AggMethod")
        agg_ = value, agg_at_ = {at, 1};
      else if (key == "DefuzzMethod")
        defuzz_ = value, defuzz_at_ = {at, 1};
      else if (key != "Type" && key != "Version" && key != "NumInputs" && key != "NumOutputs" &&
               key != "NumRules" && key != "NumMFs")
        fail(at, "unknown [System] key '" + key + "'");
      return;
    }
    Variable& v = section_ == Section::kInput ? static_cast<Variable&>(engine_.inputs.back())
                                              : engine_.outputs.back();
    if (key == "Name") {
      v.name = value;
    } else if (key == "Enabled") {
      v.enabled = number(value, at) == 1.0;
    } else if (key == "Range") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        fail(at, "expected Range=[minimum maximum], found '" + value + "'");
      std::istringstream words(value.substr(1, value.size() - 2));
      std::string a, b, extra;
      if (!(words >> a >> b) || (words >> extra))
        fail(at, "expected Range=[minimum maximum], found '" + value + "'");
      v.minimum = number(a, at);
      v.maximum = number(b, at);
    } else if (key.rfind("MF", 0) == 0) {
      v.terms.push_back(term(value, at));
    } else if (key == "NumMFs") {
    } else if (section_ == Section::kOutput && key == "Default") {
      engine_.outputs.back().default_value = number(value, at);
    } else if (section_ == Section::kOutput && key == "LockPrevious") {
      engine_.outputs.back().lock_previous = number(value, at) == 1.0;
    } else if (section_ == Section::kOutput && key == "LockRange") {
      v.lock_range = number(value, at) == 1.0;
    } else {
      fail(at, "unknown key '" + key + "'");
    }
  }

  // name:class,[parameters]
  Term term(std::string value, int at) {
    value.erase(
        std::remove_if(value.begin(), value.end(), [](char c) { return c == '[' || c == ']'; }),
        value.end());
    const auto colon = value.find(':');
    const auto comma = value.find(',', colon == std::string::npos ? 0 : colon);
    if (colon == std::string::npos || comma == std::string::npos)
      fail(at, "expected MFn='name':'type',[parameters], found '" + value + "'");
    const std::string name = trim(value.substr(0, colon));
    const std::string type = trim(value.substr(colon + 1, comma - colon - 1));
    const std::string params = trim(value.substr(comma + 1));
    const std::string kind_name = from_fis(kTerms, type);
    TermKind kind;
    if (!term_kind_from_name(kind_name, kind))
      fail(at, "unknown membership function '" + type + "'");
    std::string text = params;
    if (kind != TermKind::kFunction) {
      std::vector<std::string> words;
      std::istringstream in(params);
      for (std::string w; in >> w;) words.push_back(w);
      const auto order = fis_order(kind);
      if (!order.empty() && words.size() >= order.size()) {
        std::vector<std::string> sorted = words;
        for (std::size_t i = 0; i < order.size(); ++i)
          sorted[static_cast<std::size_t>(order[i])] = words[i];
        words = sorted;
      }
      text.clear();
      for (const auto& w : words) text += " " + w;
    } else {
      text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
      text = " " + text;
    }
    return detail::parse_term(name + " " + kind_name + text, file_, {at, 1}, 1, "fis");
  }

  // fuzzylite's Engine::configure: the [System] methods for every block and output.
  void configure(RuleBlock& block) {
    block.conjunction = from_fis(kNorms, and_);
    block.disjunction = from_fis(kNorms, or_);
    block.implication = from_fis(kNorms, imp_);
    block.conjunction_at = and_at_.line ? and_at_ : system_at_;
    block.disjunction_at = or_at_.line ? or_at_ : system_at_;
    block.implication_at = imp_at_.line ? imp_at_ : system_at_;
    block.activation = "General";
    for (auto& o : engine_.outputs) {
      o.aggregation = from_fis(kNorms, agg_);
      o.aggregation_at = agg_at_.line ? agg_at_ : system_at_;
      o.defuzzifier_at = defuzz_at_.line ? defuzz_at_ : system_at_;
      o.defuzzifier.kind = from_fis(kDefuzzifiers, defuzz_);
      o.defuzzifier.resolution = 100;
      o.defuzzifier.type = "Automatic";
    }
  }

  std::string proposition(double code, const Variable& v, int at) {
    const double magnitude = std::fabs(code);
    // A code past the terms (1e309, 3e9) is refused before it becomes an int.
    if (!(magnitude < static_cast<double>(v.terms.size()) + 1))
      fail(at, "rule code " + format_number(code) + " names no term of '" + v.name +
                   "', which has " + std::to_string(v.terms.size()));
    const int index = static_cast<int>(std::floor(magnitude)) - 1;
    const double fraction = std::fmod(magnitude, 1.0);
    if (index >= static_cast<int>(v.terms.size()))
      fail(at, "rule code " + format_number(code) + " names term " + std::to_string(index + 1) +
                   " of '" + v.name + "', which has " + std::to_string(v.terms.size()));
    std::string out = v.name + " is ";
    if (code < 0) out += "not ";
    if (is_eq(fraction, 0.01))
      out += "seldom ";
    else if (is_eq(fraction, 0.05))
      out += "somewhat ";
    else if (is_eq(fraction, 0.2))
      out += "very ";
    else if (is_eq(fraction, 0.3))
      out += "extremely ";
    else if (is_eq(fraction, 0.4))
      out += "very very ";
    else if (is_eq(fraction, 0.99))
      out += "any ";
    else if (!is_eq(fraction, 0.0))
      fail(at, "no FIS hedge has the code fraction " + format_number(fraction));
    if (index >= 0) out += v.terms[static_cast<std::size_t>(index)].name;
    return out;  // "x is any " keeps its space, as fuzzylite's rule text does
  }

  // "in_1 ... in_n, out_1 ... out_m (weight) : connector" to an FLL rule.
  Rule rule(const std::string& line, int at) {
    const auto comma = line.find(','), colon = line.find(':');
    if (comma == std::string::npos || colon == std::string::npos || colon < comma)
      fail(at, "expected a rule 'inputs, outputs (weight) : 1|2', found '" + line + "'");
    std::vector<std::string> ins, outs;
    std::istringstream a(line.substr(0, comma)), b(line.substr(comma + 1, colon - comma - 1));
    for (std::string w; a >> w;) ins.push_back(w);
    for (std::string w; b >> w;) outs.push_back(w);
    if (outs.empty() || outs.back().front() != '(' || outs.back().back() != ')')
      fail(at, "expected '(weight)' before ':' in rule '" + line + "'");
    const double weight = number(outs.back().substr(1, outs.back().size() - 2), at);
    outs.pop_back();
    const std::string connector = trim(line.substr(colon + 1));
    if (ins.size() != engine_.inputs.size() || outs.size() != engine_.outputs.size())
      fail(at, "rule '" + line + "' has " + std::to_string(ins.size()) + " input and " +
                   std::to_string(outs.size()) + " output codes; the system has " +
                   std::to_string(engine_.inputs.size()) + " and " +
                   std::to_string(engine_.outputs.size()));
    if (connector != "1" && connector != "2")
      fail(at, "rule connector must be 1 (and) or 2 (or), found '" + connector + "'");
    std::string text = "if";
    bool first = true;
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const double code = number(ins[i], at);
      if (is_eq(code, 0.0)) continue;
      text += (first              ? " "
               : connector == "1" ? " and "
                                  : " or ") +
              proposition(code, engine_.inputs[i], at);
      first = false;
    }
    if (first)
      fail(at, "rule '" + line +
                   "' has no input proposition (a FIS cannot express a rule over output "
                   "variables)");
    text += " then";
    first = true;
    for (std::size_t i = 0; i < outs.size(); ++i) {
      const double code = number(outs[i], at);
      if (is_eq(code, 0.0)) continue;
      text += (first ? " " : " and ") + proposition(code, engine_.outputs[i], at);
      first = false;
    }
    if (!is_eq(weight, 1.0)) text += " with " + format_number(weight);
    return detail::parse_rule(engine_, text, file_, {at, 1}, "fis");
  }

  std::string_view text_;
  std::string file_;
  Engine engine_;
  Section section_ = Section::kNone;
  std::string and_, or_, imp_, agg_, defuzz_;
  SourcePosition system_at_{1, 1}, and_at_, or_at_, imp_at_, agg_at_, defuzz_at_;
  std::vector<std::pair<std::string, int>> rule_lines_;
};

}  // namespace

Engine read_fis(std::string_view text, const std::string& file) {
  return FisReader(text, file).read();
}

}  // namespace pfnav::fuzzy
