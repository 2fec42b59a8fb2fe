#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "pfnav/fuzzy/fll.hpp"

namespace pfnav::fuzzy {

namespace {

// fuzzylite writes three decimals; a value that three decimals would change is written in
// full (shortest exact form), so that write → read is lossless.
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char three[64];
  std::snprintf(three, sizeof three, "%.3f", v);
  if (std::strtod(three, nullptr) == v) return three;
  char exact[64];
  const auto r = std::to_chars(exact, exact + sizeof exact, v);
  return std::string(exact, r.ptr);
}

std::string boolean(bool b) {
  return b ? "true" : "false";
}
std::string none_if_empty(const std::string& s) {
  return s.empty() ? "none" : s;
}

void write_terms(std::ostringstream& o, const std::vector<Term>& terms) {
  for (const auto& t : terms) {
    o << "  term: " << t.name << ' ' << term_kind_name(t.kind);
    if (t.kind == TermKind::kFunction) {
      o << ' ' << t.formula << '\n';
      continue;
    }
    for (double p : t.parameters) o << ' ' << number(p);
    if (t.height != 1.0) o << ' ' << number(t.height);
    o << '\n';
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
