// MATLAB's Fuzzy Logic Toolbox .fis files, read as fuzzylite 6 does (its importer and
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
using detail::trim;
using namespace detail::fis;

}  // namespace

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
