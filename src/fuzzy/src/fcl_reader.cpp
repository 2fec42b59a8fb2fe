// IEC 61131-7 Fuzzy Control Language, read as fuzzylite 6 does (its exports are the examples'
// .fcl files). Terms and rules are read in FLL's own grammar inside the blocks.

#include <algorithm>
#include <sstream>

#include "fcl_names.hpp"
#include "fll_grammar.hpp"
#include "number_format.hpp"
#include "pfnav/fuzzy/formats.hpp"

namespace pfnav::fuzzy {

namespace {

using detail::trim;
using namespace detail::fcl;

class FclReader {
 public:
  FclReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  Engine read() {
    std::istringstream lines{std::string(text_)};
    std::string raw;
    int line_no = 0, opened_at = 0;
    std::string block, closing;
    std::vector<std::pair<std::string, int>> body;
    while (std::getline(lines, raw)) {
      ++line_no;
      std::string line = strip(raw);
      if (line.empty() || line[0] == '%') continue;
      std::istringstream words(line);
      std::string first;
      words >> first;
      if (first == "FUNCTION_BLOCK") {
        engine_.name = trim(line.substr(first.size()));
        continue;
      }
      if (first == "END_FUNCTION_BLOCK") break;
      const std::string close = closing_of(first);
      if (block.empty()) {
        if (close.empty()) fail(line_no, "unknown block '" + first + "'");
        block = first;
        closing = close;
        opened_at = line_no;
        body.assign(1, {line, line_no});
      } else if (first == closing) {
        process(block, body);
        block.clear();
      } else if (!close.empty()) {
        fail(line_no, "expected " + closing + " before " + first);
      } else {
        body.push_back({line, line_no});
      }
    }
    if (!block.empty()) fail(opened_at, block + " is not closed by " + closing);
    for (const auto& [b, text, at] : rules_)
      engine_.rule_blocks[b].rules.push_back(
          detail::parse_rule(engine_, text, file_, {at, 1}, "fcl"));
    return std::move(engine_);
  }

 private:
  static std::string closing_of(const std::string& tag) {
    if (tag == "VAR_INPUT" || tag == "VAR_OUTPUT") return "END_VAR";
    if (tag == "FUZZIFY") return "END_FUZZIFY";
    if (tag == "DEFUZZIFY") return "END_DEFUZZIFY";
    if (tag == "RULEBLOCK") return "END_RULEBLOCK";
    return "";
  }
  static std::string strip(std::string s) {  // FCL's ';' terminators go too
    s.erase(std::remove(s.begin(), s.end(), ';'), s.end());
    return detail::strip_comments(s);
  }
  [[noreturn]] void fail(int line, const std::string& message) {
    throw InputError(Diagnostic{file_, {line, 1}, "fcl", message, {}});
  }
  double number(const std::string& w, int line) {
    const auto v = detail::parse_number(trim(w));
    if (!v) fail(line, "expected a number, found '" + trim(w) + "'");
    return *v;
  }
  // The value after "KEY :" (or "KEY :=").
  std::string value_of(const std::string& line, int at) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) fail(at, "expected 'key : value', found '" + line + "'");
    const auto start = colon + (colon + 1 < line.size() && line[colon + 1] == '=' ? 2 : 1);
    return trim(line.substr(start));
  }

  using Body = std::vector<std::pair<std::string, int>>;

  void process(const std::string& block, const Body& body) {
    const std::string name = trim(body[0].first.substr(block.size()));
    if (block == "VAR_INPUT" || block == "VAR_OUTPUT") {
      for (std::size_t i = 1; i < body.size(); ++i) {
        const auto& [line, at] = body[i];
        const auto colon = line.find(':');
        if (colon == std::string::npos) fail(at, "expected 'name: REAL', found '" + line + "'");
        if (block == "VAR_INPUT")
          engine_.inputs.emplace_back().name = trim(line.substr(0, colon));
        else
          engine_.outputs.emplace_back().name = trim(line.substr(0, colon));
      }
    } else if (block == "FUZZIFY" || block == "DEFUZZIFY") {
      variable(block == "FUZZIFY", name, body);
    } else {
      rule_block(name, body);
    }
  }

  template <class V>
  V& find(std::vector<V>& vars, const std::string& name, int at, const char* what) {
    for (auto& v : vars) {
      if (v.name == name) return v;
    }
    fail(at, std::string(what) + " '" + name + "' is not declared in VAR_" +
                 (std::string(what) == "input" ? "INPUT" : "OUTPUT"));
  }

  void variable(bool input, const std::string& name, const Body& body) {
    Variable& v = input
                      ? static_cast<Variable&>(find(engine_.inputs, name, body[0].second, "input"))
                      : find(engine_.outputs, name, body[0].second, "output");
    OutputVariable* out = input ? nullptr : static_cast<OutputVariable*>(&v);
    if (out) out->aggregation_at = out->defuzzifier_at = {body[0].second, 1};
    for (std::size_t i = 1; i < body.size(); ++i) {
      const auto& [line, at] = body[i];
      std::istringstream words(line);
      std::string key;
      words >> key;
      if (key == "RANGE") {
        std::string range = value_of(line, at);
        range.erase(std::remove_if(range.begin(), range.end(),
                                   [](char c) { return c == '(' || c == ')' || c == ' '; }),
                    range.end());
        const auto dots = range.find("..");
        if (dots == std::string::npos) fail(at, "expected RANGE := (minimum .. maximum)");
        v.minimum = number(range.substr(0, dots), at);
        v.maximum = number(range.substr(dots + 2), at);
      } else if (key == "ENABLED") {
        v.enabled = boolean(value_of(line, at), at);
      } else if (key == "TERM") {
        v.terms.push_back(term(line, at));
      } else if (out && key == "METHOD") {
        out->defuzzifier.kind = from_fcl(kDefuzzifiers, value_of(line, at));
        out->defuzzifier_at = {at, 1};
      } else if (out && key == "ACCU") {
        out->aggregation = from_fcl(kNorms, value_of(line, at));
        out->aggregation_at = {at, 1};
      } else if (out && key == "DEFAULT") {
        const std::string value = value_of(line, at);
        const auto bar = value.find('|');
        out->default_value = number(value.substr(0, bar), at);
        if (bar != std::string::npos) {
          if (trim(value.substr(bar + 1)) != "NC") fail(at, "expected NC after '|'");
          out->lock_previous = true;
        }
      } else if (out && key == "LOCK") {
        const std::string value = value_of(line, at);
        out->lock_previous = value.find("PREVIOUS") != std::string::npos;
        out->lock_range = value.find("RANGE") != std::string::npos;
        if (!out->lock_previous && !out->lock_range)
          fail(at, "expected LOCK : PREVIOUS | RANGE, found '" + value + "'");
      } else {
        fail(at, "unexpected '" + key + "' in " + (input ? "FUZZIFY " : "DEFUZZIFY ") + name);
      }
    }
  }

  bool boolean(const std::string& v, int at) {
    if (v == "TRUE") return true;
    if (v == "FALSE") return false;
    fail(at, "expected TRUE or FALSE, found '" + v + "'");
  }

  // TERM name := Kind parameters | number (a Constant) | (x, y) (x, y) ... (a Discrete)
  Term term(const std::string& line, int at) {
    const auto assign = line.find(":=");
    if (assign == std::string::npos) fail(at, "expected TERM name := ..., found '" + line + "'");
    const std::string name = trim(line.substr(4, assign - 4));
    std::string value = trim(line.substr(assign + 2));
    if (value.empty()) fail(at, "term '" + name + "' has no definition");
    std::string text;
    if (value[0] == '(') {
      std::replace_if(
          value.begin(), value.end(), [](char c) { return c == '(' || c == ')' || c == ','; }, ' ');
      text = name + " Discrete " + value;
    } else if (std::isdigit(static_cast<unsigned char>(value[0])) || value[0] == '-' ||
               value[0] == '+' || value[0] == '.' || value.rfind("nan", 0) == 0 ||
               value.rfind("inf", 0) == 0) {
      text = name + " Constant " + value;
    } else {
      text = name + " " + value;
    }
    return detail::parse_term(text, file_, {at, 1}, 1, "fcl");
  }

  void rule_block(const std::string& name, const Body& body) {
    RuleBlock& b = engine_.rule_blocks.emplace_back();
    b.name = name;
    b.activation = "General";
    b.position = b.conjunction_at = b.disjunction_at = b.implication_at = {body[0].second, 1};
    const std::size_t index = engine_.rule_blocks.size() - 1;
    for (std::size_t i = 1; i < body.size(); ++i) {
      const auto& [line, at] = body[i];
      const std::string key = line.substr(0, line.find_first_of(" :"));
      if (key == "AND")
        b.conjunction = from_fcl(kNorms, value_of(line, at)), b.conjunction_at = {at, 1};
      else if (key == "OR")
        b.disjunction = from_fcl(kNorms, value_of(line, at)), b.disjunction_at = {at, 1};
      else if (key == "ACT")
        b.implication = from_fcl(kNorms, value_of(line, at)), b.implication_at = {at, 1};
      else if (key == "ENABLED")
        b.enabled = boolean(value_of(line, at), at);
      else if (key == "RULE")
        rules_.push_back({index, value_of(line, at), at});
      else
        fail(at, "unexpected '" + key + "' in RULEBLOCK " + name);
    }
  }

  std::string_view text_;
  std::string file_;
  Engine engine_;
  struct PendingRule {
    std::size_t block;
    std::string text;
    int line;
  };
  std::vector<PendingRule> rules_;
};

}  // namespace

Engine read_fcl(std::string_view text, const std::string& file) {
  return FclReader(text, file).read();
}

}  // namespace pfnav::fuzzy
