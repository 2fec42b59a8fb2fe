#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "fll_grammar.hpp"
#include "pfnav/common/text.hpp"
#include "pfnav/fuzzy/fll.hpp"
#include "pfnav/fuzzy/operators.hpp"

namespace pfnav::fuzzy {

namespace {

using detail::parse_number;
using detail::trim;

constexpr int kMaxNesting = 64;
constexpr const char* kHedges[] = {"any", "not", "extremely", "seldom", "somewhat", "very"};

bool is_hedge(const std::string& w) {
  for (const char* h : kHedges) {
    if (w == h) return true;
  }
  return false;
}

struct Token {
  std::string text;
  int column;  // 1-based
};

// Words of `s` (parentheses are words of their own), with their columns in the line.
std::vector<Token> tokenize(const std::string& s, int first_column) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    if (s[i] == '(' || s[i] == ')') {
      out.push_back({std::string(1, s[i]), first_column + static_cast<int>(i)});
      ++i;
      continue;
    }
    const std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != '(' &&
           s[i] != ')')
      ++i;
    out.push_back({s.substr(b, i - b), first_column + static_cast<int>(b)});
  }
  return out;
}

bool is_tnorm_name(const std::string& v) {
  Norm n;
  return norm_from_name(v, n) && is_tnorm(n);
}

// A rule against the variables of an engine (shared by the FLL, FIS and FCL readers).
struct RuleParser {
  const Engine& engine;
  const std::string& file;
  Category category;
  std::vector<Token> tokens;
  std::size_t next = 0;
  int line;
  Rule rule;

  [[noreturn]] void fail_at(std::size_t k, const std::string& message) {
    const int col =
        k < tokens.size()
            ? tokens[k].column
            : (tokens.empty() ? 1
                              : tokens.back().column + static_cast<int>(tokens.back().text.size()));
    throw InputError(Diagnostic{file, {line, col}, category, "rule: " + message, {}});
  }
  const std::string& peek() const {
    static const std::string kEnd;
    return next < tokens.size() ? tokens[next].text : kEnd;
  }
  void expect(const std::string& word) {
    if (peek() != word) fail_at(next, "expected '" + word + "'" + found());
    ++next;
  }
  std::string found() const {
    return next < tokens.size() ? ", found '" + tokens[next].text + "'" : " at the end of the rule";
  }

  Proposition proposition(bool consequent) {
    if (next >= tokens.size()) fail_at(next, "expected a variable at the end of the rule");
    const auto& name = tokens[next].text;
    Proposition p;
    bool found_var = false;
    for (std::size_t i = 0; i < engine.inputs.size() && !found_var; ++i) {
      if (engine.inputs[i].name == name && !consequent) {
        p.variable = i;
        found_var = true;
      }
    }
    for (std::size_t i = 0; i < engine.outputs.size() && !found_var; ++i) {
      if (engine.outputs[i].name == name) {
        p.variable = i;
        p.output = true;
        found_var = true;
      }
    }
    if (!found_var) {
      fail_at(next, std::string("unknown ") + (consequent ? "output" : "input") + " variable '" +
                        name + "'");
    }
    ++next;
    expect("is");
    while (is_hedge(peek())) {
      if (peek() == "any") {
        p.any = true;
        ++next;
        return p;
      }
      p.hedges.push_back(peek());
      ++next;
    }
    if (next >= tokens.size()) fail_at(next, "expected a term of '" + name + "'");
    const auto& terms =
        p.output ? engine.outputs[p.variable].terms : engine.inputs[p.variable].terms;
    for (std::size_t t = 0; t < terms.size(); ++t) {
      if (terms[t].name == tokens[next].text) {
        p.term = t;
        ++next;
        return p;
      }
    }
    fail_at(next, "'" + name + "' has no term '" + tokens[next].text + "'");
  }

  int depth = 0;
  int primary() {
    if (peek() == "(") {
      if (++depth > kMaxNesting)
        fail_at(next, "parentheses nested deeper than " + std::to_string(kMaxNesting));
      ++next;
      const int e = or_expression();
      expect(")");
      --depth;
      return e;
    }
    rule.antecedent.push_back({Expression::Kind::kProposition, proposition(false), -1, -1});
    return static_cast<int>(rule.antecedent.size() - 1);
  }
  int and_expression() {
    int left = primary();
    while (peek() == "and") {
      ++next;
      const int right = primary();
      rule.antecedent.push_back({Expression::Kind::kAnd, {}, left, right});
      left = static_cast<int>(rule.antecedent.size() - 1);
    }
    return left;
  }
  int or_expression() {
    int left = and_expression();
    while (peek() == "or") {
      ++next;
      const int right = and_expression();
      rule.antecedent.push_back({Expression::Kind::kOr, {}, left, right});
      left = static_cast<int>(rule.antecedent.size() - 1);
    }
    return left;
  }

  Rule parse(const std::string& text, SourcePosition at) {
    rule.text = text;
    rule.position = at;
    expect("if");
    const int root = or_expression();
    // Make the root the last element, as evaluation expects.
    if (root != static_cast<int>(rule.antecedent.size()) - 1) fail_at(next, "malformed antecedent");
    expect("then");
    rule.consequent.push_back(proposition(true));
    while (peek() == "and") {
      ++next;
      rule.consequent.push_back(proposition(true));
    }
    if (peek() == "with") {
      const std::size_t weight_at = next + 1;
      ++next;
      if (next >= tokens.size()) fail_at(next, "expected a weight after 'with'");
      const auto w = parse_number(tokens[next].text);
      if (!w) fail_at(next, "expected a weight after 'with'" + found());
      if (!std::isfinite(*w) || *w < 0)
        fail_at(weight_at,
                "a rule's weight is a number from 0 to 1, not '" + tokens[weight_at].text + "'");
      rule.weight = *w;
      ++next;
    }
    if (next < tokens.size()) fail_at(next, "unexpected '" + tokens[next].text + "'");
    return std::move(rule);
  }
};

class FllReader {
 public:
  FllReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  Engine read() {
    // Windows (CR LF) and classic Mac (CR alone) line ends read as LF: a CR-only file is not
    // one long line.
    std::string text(text_);
    std::size_t write = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\r') {
        text[write++] = '\n';
        if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      } else {
        text[write++] = text[i];
      }
    }
    text.resize(write);
    if (const auto bad = invalid_utf8_at(text); bad >= 0) {
      const auto at = position_of_offset(text, bad);
      fail(at.line, at.column, "not UTF-8 text (byte " + std::to_string(bad + 1) + ")");
    }
    std::istringstream lines{text};
    std::string raw;
    int line_no = 0;
    while (std::getline(lines, raw)) {
      ++line_no;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const auto hash = raw.find('#');
      if (hash != std::string::npos) raw.erase(hash);
      const auto b = raw.find_first_not_of(" \t");
      if (b == std::string::npos) continue;
      const auto colon = raw.find(':', b);
      if (colon == std::string::npos) {
        fail(line_no, static_cast<int>(b) + 1, "expected 'key: value', found '" + trim(raw) + "'");
      }
      const std::string key = trim(raw.substr(b, colon - b));
      const std::string value = trim(raw.substr(colon + 1));
      const int value_col =
          static_cast<int>(raw.find_first_not_of(" \t", colon + 1) == std::string::npos
                               ? colon + 2
                               : raw.find_first_not_of(" \t", colon + 1) + 1);
      line(key, value, {line_no, static_cast<int>(b) + 1}, value_col);
    }
    if (!seen_engine_)
      fail(1, 1,
           "not a fuzzylite engine: no 'Engine:' line" +
               std::string(text.find_first_not_of(" \t\n") == std::string::npos
                               ? " (the file is empty)"
                               : ""));
    if (engine_.outputs.empty()) fail(1, 1, "the engine has no output variable");
    resolve_rules();
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return std::move(engine_);
  }

 private:
  enum class Section { kNone, kEngine, kInput, kOutput, kRuleBlock };
  struct PendingRule {
    std::size_t block;
    std::string text;
    SourcePosition position;
  };

  [[noreturn]] void fail(int line, int col, std::string message) {
    throw InputError(Diagnostic{file_, {line, col}, "fll", std::move(message), {}});
  }
  void problem(SourcePosition at, std::string message) {
    problems_.push_back(Diagnostic{file_, at, "fll", std::move(message), {}});
  }

  bool parse_bool(const std::string& v, SourcePosition at, int col) {
    if (v == "true") return true;
    if (v == "false") return false;
    fail(at.line, col, "expected 'true' or 'false', found '" + v + "'");
  }

  double number(const std::string& w, int line, int col) {
    const auto v = parse_number(w);
    if (!v) fail(line, col, "expected a number, found '" + printable(w) + "'");
    return *v;
  }
  double finite(const std::string& w, int line, int col) {
    const double v = number(w, line, col);
    if (!std::isfinite(v)) fail(line, col, "expected a finite number, found '" + w + "'");
    return v;
  }

  void line(const std::string& key, const std::string& value, SourcePosition at, int col) {
    if (key == "Engine") {
      seen_engine_ = true;
      section_ = Section::kEngine;
      engine_.name = value;
      return;
    }
    if (key == "InputVariable") {
      section_ = Section::kInput;
      engine_.inputs.push_back({});
      engine_.inputs.back().name = value;
      engine_.inputs.back().position = at;
      return;
    }
    if (key == "OutputVariable") {
      section_ = Section::kOutput;
      engine_.outputs.push_back({});
      engine_.outputs.back().name = value;
      engine_.outputs.back().position = at;
      return;
    }
    if (key == "RuleBlock") {
      section_ = Section::kRuleBlock;
      engine_.rule_blocks.push_back({});
      engine_.rule_blocks.back().name = value;
      engine_.rule_blocks.back().position = at;
      return;
    }
    switch (section_) {
      case Section::kNone:
        fail(at.line, at.column, "'" + key + "' before any 'Engine:' section");
      case Section::kEngine:
        if (key == "description") {
          engine_.description = value;
          return;
        }
        break;
      case Section::kInput:
        if (variable_key(engine_.inputs.back(), key, value, at, col)) return;
        break;
      case Section::kOutput:
        if (output_key(engine_.outputs.back(), key, value, at, col)) return;
        break;
      case Section::kRuleBlock:
        if (rule_block_key(engine_.rule_blocks.back(), key, value, at, col)) return;
        break;
    }
    fail(at.line, at.column, "unknown key '" + key + "' here");
  }

  bool variable_key(Variable& v, const std::string& key, const std::string& value,
                    SourcePosition at, int col) {
    if (key == "description") {
      v.description = value;
    } else if (key == "enabled") {
      v.enabled = parse_bool(value, at, col);
    } else if (key == "range") {
      const auto words = tokenize(value, col);
      if (words.size() != 2) fail(at.line, col, "range takes two numbers: minimum maximum");
      v.minimum = finite(words[0].text, at.line, words[0].column);
      v.maximum = finite(words[1].text, at.line, words[1].column);
      if (!(v.minimum < v.maximum))
        fail(at.line, words[1].column,
             "the range's maximum must be greater than its minimum (" + words[0].text + ")");
    } else if (key == "lock-range") {
      v.lock_range = parse_bool(value, at, col);
    } else if (key == "term") {
      v.terms.push_back(term(value, at, col));
    } else {
      return false;
    }
    return true;
  }

  bool output_key(OutputVariable& v, const std::string& key, const std::string& value,
                  SourcePosition at, int col) {
    if (variable_key(v, key, value, at, col)) return true;
    if (key == "aggregation" || key == "accumulation") {
      v.aggregation = value == "none" ? "" : value;
      v.aggregation_at = {at.line, col};
      Norm n;
      if (!norm_from_name(v.aggregation, n) || (n != Norm::kNone && is_tnorm(n)))
        fail(at.line, col,
             "unknown aggregation '" + printable(value) +
                 "' (an S-norm: Maximum, "
                 "AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum, HamacherSum, "
                 "NilpotentMaximum, NormalizedSum, UnboundedSum, or none)");
    } else if (key == "defuzzifier") {
      v.defuzzifier_at = {at.line, col};
      const auto words = tokenize(value, col);
      if (words.empty()) fail(at.line, col, "defuzzifier needs a name");
      v.defuzzifier.kind = words[0].text == "none" ? "" : words[0].text;
      if (words.size() > 1) {
        const auto& w = words[1];
        if (v.defuzzifier.kind.rfind("Weighted", 0) == 0) {
          v.defuzzifier.type = w.text;
        } else {
          const double resolution = finite(w.text, at.line, w.column);
          if (resolution < 1 || resolution > 1e6 || resolution != std::floor(resolution))
            fail(at.line, w.column,
                 "the defuzzifier's resolution is a whole number from 1 to 1000000, not " + w.text);
          v.defuzzifier.resolution = static_cast<int>(resolution);
        }
      }
    } else if (key == "default") {
      v.default_value = number(value, at.line, col);  // nan: "no value", as fuzzylite writes it
      if (std::isinf(v.default_value))
        fail(at.line, col, "the default is a finite number or nan, not " + value);
    } else if (key == "lock-previous" || key == "lock-valid") {
      v.lock_previous = parse_bool(value, at, col);
    } else {
      return false;
    }
    return true;
  }

  bool rule_block_key(RuleBlock& b, const std::string& key, const std::string& value,
                      SourcePosition at, int col) {
    const auto norm = [](const std::string& v) { return v == "none" ? std::string() : v; };
    // A misspelt operator is one error here, at its place (not one per rule that uses it).
    const auto check = [&](const std::string& name, bool tnorm, const char* what) {
      Norm n;
      if (!norm_from_name(name, n) || (n != Norm::kNone && is_tnorm(n) != tnorm))
        fail(at.line, col,
             std::string("unknown ") + what + " '" + printable(value) + "' (" +
                 (tnorm ? "a T-norm: Minimum, AlgebraicProduct, BoundedDifference, "
                          "DrasticProduct, EinsteinProduct, HamacherProduct, NilpotentMinimum"
                        : "an S-norm: Maximum, AlgebraicSum, BoundedSum, DrasticSum, "
                          "EinsteinSum, HamacherSum, NilpotentMaximum, NormalizedSum, "
                          "UnboundedSum") +
                 ", or none)");
    };
    if (key == "description") {
      b.description = value;
    } else if (key == "enabled") {
      b.enabled = parse_bool(value, at, col);
    } else if (key == "conjunction") {
      b.conjunction = norm(value);
      b.conjunction_at = {at.line, col};
      check(b.conjunction, true, "conjunction");
    } else if (key == "disjunction") {
      b.disjunction = norm(value);
      b.disjunction_at = {at.line, col};
      check(b.disjunction, false, "disjunction");
    } else if (key == "implication" || (key == "activation" && is_tnorm_name(value))) {
      // fuzzylite 5 called the implication "activation": a T-norm there is the implication.
      b.implication = norm(value);
      b.implication_at = {at.line, col};
      check(b.implication, true, "implication");
    } else if (key == "activation") {
      b.activation = norm(value);
      b.activation_at = {at.line, col};
    } else if (key == "rule") {
      pending_.push_back({engine_.rule_blocks.size() - 1, value, {at.line, col}});
    } else {
      return false;
    }
    return true;
  }

  Term term(const std::string& value, SourcePosition at, int col) {
    return detail::parse_term(value, file_, at, col, "fll");
  }

  // ---- rules: parsed once every variable is known -------------------------------------
  void resolve_rules() {
    for (const auto& r : pending_) {
      try {
        engine_.rule_blocks[r.block].rules.push_back(parse_rule(r.text, r.position));
      } catch (const InputError& e) {
        problems_.insert(problems_.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
  }

  Rule parse_rule(const std::string& text, SourcePosition at) {
    return detail::parse_rule(engine_, text, file_, at, "fll");
  }

  std::string_view text_;
  std::string file_;
  Engine engine_;
  Section section_ = Section::kNone;
  bool seen_engine_ = false;
  std::vector<PendingRule> pending_;
  std::vector<Diagnostic> problems_;
};

}  // namespace

namespace detail {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string strip_comments(std::string line) {
  for (const char* comment : {"//", "#"}) {
    const auto at = line.find(comment);
    if (at != std::string::npos) line.erase(at);
  }
  return trim(line);
}

std::optional<double> parse_number(const std::string& w) {
  if (w == "nan" || w == "NaN") return std::numeric_limits<double>::quiet_NaN();
  if (w == "inf" || w == "+inf") return std::numeric_limits<double>::infinity();
  if (w == "-inf") return -std::numeric_limits<double>::infinity();
  double v = 0;
  const char* b = w.data();
  const char* e = b + w.size();
  if (!w.empty() && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e) return std::nullopt;
  return v;
}

Term parse_term(const std::string& value, const std::string& file, SourcePosition at, int col,
                Category category) {
  const auto fail = [&](int line, int column, const std::string& message) {
    throw InputError(Diagnostic{file, {line, column}, category, message, {}});
  };
  const auto number = [&](const std::string& w, int line, int column) {
    const auto v = parse_number(w);
    if (!v) fail(line, column, "expected a number, found '" + printable(w) + "'");
    return *v;
  };
  const auto words = tokenize(value, col);
  if (words.size() < 2) fail(at.line, col, "term needs a name and a type");
  Term t;
  t.name = words[0].text;
  t.position = {at.line, words[0].column};
  if (!term_kind_from_name(words[1].text, t.kind)) {
    fail(at.line, words[1].column, "unknown term type '" + words[1].text + "'");
  }
  if (t.kind == TermKind::kFunction) {
    const auto start = static_cast<std::size_t>(words[1].column - col) + words[1].text.size();
    t.formula = trim(value.substr(std::min(start, value.size())));
    if (t.formula.empty()) fail(at.line, words[1].column, "Function needs a formula");
    return t;
  }
  for (std::size_t i = 2; i < words.size(); ++i) {
    const double v = number(words[i].text, at.line, words[i].column);
    // Binary's direction may be infinite (fuzzylite writes it as inf or -inf).
    const bool binary_direction = t.kind == TermKind::kBinary && i == 3 && !std::isnan(v);
    if (!std::isfinite(v) && !binary_direction)
      fail(at.line, words[i].column,
           "a term's parameters are finite numbers, not " + words[i].text);
    t.parameters.push_back(v);
  }
  const int n = term_parameter_count(t.kind);
  const auto count = static_cast<int>(t.parameters.size());
  if (t.kind == TermKind::kDiscrete) {
    if (count % 2 == 1) {
      t.height = t.parameters.back();
      t.parameters.pop_back();
    }
    if (t.parameters.empty()) fail(at.line, words[1].column, "Discrete needs pairs of x y values");
  } else if (n >= 0) {
    if (count == n + 1) {
      t.height = t.parameters.back();
      t.parameters.pop_back();
    } else if (count != n) {
      fail(at.line, words[1].column,
           std::string(term_kind_name(t.kind)) + " takes " + std::to_string(n) +
               " parameters (and an optional height), found " + std::to_string(count));
    }
  }
  return t;
}

Rule parse_rule(const Engine& engine, const std::string& text, const std::string& file,
                SourcePosition at, Category category) {
  RuleParser p{engine, file, category, tokenize(text, at.column), 0, at.line, {}};
  return p.parse(text, at);
}
}  // namespace detail

Engine read_fll(std::string_view text, const std::string& file) {
  return FllReader(text, file).read();
}

Engine read_fll_file(const std::string& path) {
  return read_fll(read_text_file(path), path);
}

}  // namespace pfnav::fuzzy
