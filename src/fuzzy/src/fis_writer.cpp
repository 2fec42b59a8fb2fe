// MATLAB's Fuzzy Logic Toolbox .fis files, written as fuzzylite 6 does (its importer and
// exporter are the reference: the examples' .fis files are its exports of their .fll twins).
// FIS keeps one set of operators for the whole engine and no per-output resolution, locks or
// descriptions; what it cannot carry is lost, as in fuzzylite (docs/fis-design.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fis_names.hpp"
#include "fll_grammar.hpp"
#include "number_format.hpp"
#include "pfnav/fuzzy/formats.hpp"
#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy {

namespace {

using detail::format_number;
using namespace detail::fis;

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

}  // namespace pfnav::fuzzy
