#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "number_format.hpp"
#include "pfnav/fuzzy/fll.hpp"

namespace pfnav::fuzzy {

namespace {

std::string number(double v) {
  return detail::format_number(v);
}

std::string boolean(bool b) {
  return b ? "true" : "false";
}
std::string none_if_empty(const std::string& s) {
  return s.empty() ? "none" : s;
}

void write_terms(std::ostringstream& o, const std::vector<Term>& terms) {
  for (const auto& t : terms) {
    o << "  term: " << t.name << ' ' << term_kind_name(t.kind) << ' '
      << detail::term_parameters_text(t) << '\n';
  }
}

void write_common(std::ostringstream& o, const Variable& v) {
  if (!v.description.empty()) o << "  description: " << v.description << '\n';
  o << "  enabled: " << boolean(v.enabled) << '\n'
    << "  range: " << number(v.minimum) << ' ' << number(v.maximum) << '\n'
    << "  lock-range: " << boolean(v.lock_range) << '\n';
}

}  // namespace

std::string write_fll(const Engine& e) {
  std::ostringstream o;
  o << "Engine: " << e.name << '\n';
  if (!e.description.empty()) o << "description: " << e.description << '\n';
  for (const auto& v : e.inputs) {
    o << "InputVariable: " << v.name << '\n';
    write_common(o, v);
    write_terms(o, v.terms);
  }
  for (const auto& v : e.outputs) {
    o << "OutputVariable: " << v.name << '\n';
    write_common(o, v);
    o << "  aggregation: " << none_if_empty(v.aggregation) << '\n';
    o << "  defuzzifier: " << none_if_empty(v.defuzzifier.kind);
    if (v.defuzzifier.kind.rfind("Weighted", 0) == 0) {
      o << ' ' << v.defuzzifier.type;
    } else if (!v.defuzzifier.kind.empty()) {
      o << ' ' << v.defuzzifier.resolution;
    }
    o << '\n'
      << "  default: " << number(v.default_value) << '\n'
      << "  lock-previous: " << boolean(v.lock_previous) << '\n';
    write_terms(o, v.terms);
  }
  for (const auto& b : e.rule_blocks) {
    o << "RuleBlock: " << b.name << '\n';
    if (!b.description.empty()) o << "  description: " << b.description << '\n';
    o << "  enabled: " << boolean(b.enabled) << '\n'
      << "  conjunction: " << none_if_empty(b.conjunction) << '\n'
      << "  disjunction: " << none_if_empty(b.disjunction) << '\n'
      << "  implication: " << none_if_empty(b.implication) << '\n'
      << "  activation: " << none_if_empty(b.activation) << '\n';
    for (const auto& r : b.rules) o << "  rule: " << r.text << '\n';
  }
  return o.str();
}

}  // namespace pfnav::fuzzy
