// IEC 61131-7 Fuzzy Control Language, written as fuzzylite 6 does (its exports are the
// examples' .fcl files). Terms and rules are written in FLL's own grammar inside the blocks.

#include <algorithm>
#include <sstream>

#include "fcl_names.hpp"
#include "fll_grammar.hpp"
#include "number_format.hpp"
#include "pfnav/fuzzy/formats.hpp"

namespace pfnav::fuzzy {

namespace {

using detail::format_number;
using namespace detail::fcl;

std::string fcl_term(const Term& t) {
  if (t.kind == TermKind::kConstant) return format_number(t.parameters.at(0));
  if (t.kind == TermKind::kDiscrete) {
    std::string out;
    for (std::size_t i = 0; i + 1 < t.parameters.size(); i += 2) {
      out += (i ? " (" : "(") + format_number(t.parameters[i]) + ", " +
             format_number(t.parameters[i + 1]) + ")";
    }
    return out;
  }
  return std::string(term_kind_name(t.kind)) + " " + detail::term_parameters_text(t);
}

}  // namespace

std::string write_fcl(const Engine& e) {
  std::ostringstream o;
  o << "//Code automatically generated with fuzzylite 6.0.\n\n";
  o << "FUNCTION_BLOCK " << e.name << "\n\n";
  o << "VAR_INPUT\n";
  for (const auto& v : e.inputs) o << "  " << v.name << ": REAL;\n";
  o << "END_VAR\n\nVAR_OUTPUT\n";
  for (const auto& v : e.outputs) o << "  " << v.name << ": REAL;\n";
  o << "END_VAR\n\n";
  const auto range_and_terms = [&](const Variable& v) {
    o << "  RANGE := (" << format_number(v.minimum) << " .. " << format_number(v.maximum) << ");\n";
    for (const auto& t : v.terms) o << "  TERM " << t.name << " := " << fcl_term(t) << ";\n";
  };
  for (const auto& v : e.inputs) {
    o << "FUZZIFY " << v.name << "\n";
    range_and_terms(v);
    o << "END_FUZZIFY\n\n";
  }
  for (const auto& v : e.outputs) {
    o << "DEFUZZIFY " << v.name << "\n";
    range_and_terms(v);
    if (!v.defuzzifier.kind.empty())
      o << "  METHOD : " << to_fcl(kDefuzzifiers, v.defuzzifier.kind) << ";\n";
    if (!v.aggregation.empty()) o << "  ACCU : " << to_fcl(kNorms, v.aggregation) << ";\n";
    o << "  DEFAULT := " << format_number(v.default_value) << (v.lock_previous ? " | NC" : "")
      << ";\n";
    o << "END_DEFUZZIFY\n\n";
  }
  for (const auto& b : e.rule_blocks) {
    o << "RULEBLOCK " << b.name << "\n";
    if (!b.conjunction.empty()) o << "  AND : " << to_fcl(kNorms, b.conjunction) << ";\n";
    if (!b.disjunction.empty()) o << "  OR : " << to_fcl(kNorms, b.disjunction) << ";\n";
    if (!b.implication.empty()) o << "  ACT : " << to_fcl(kNorms, b.implication) << ";\n";
    for (std::size_t r = 0; r < b.rules.size(); ++r)
      o << "  RULE " << r + 1 << " : " << b.rules[r].text << "\n";
    o << "END_RULEBLOCK\n\n";
  }
  o << "END_FUNCTION_BLOCK\n";
  return o.str();
}

}  // namespace pfnav::fuzzy
