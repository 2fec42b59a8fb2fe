// The text syntax for queries (docs/queries.md): a recursive-descent parser over a small lexer.
// Precedence, loosest first: `->`, `||`, `&&`, LTL `U`, the prefix operators (`!`, `EF`, `AG`,
// `AF`, `EG`, `EX`, `AX`, `F`, `G`, `X`), then comparisons of token sums.

#include <algorithm>
#include <cctype>
#include <utility>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/common/text.hpp"
#include "pfnav/petri/query.hpp"

namespace pfnav::petri {

namespace {

using K = TemporalFormula::Kind;

struct Token {
  enum class Type { kWord, kQuoted, kNumber, kSymbol, kEnd };
  Type type = Type::kEnd;
  std::string text;
  std::size_t at = 0;  // byte offset in the query
};

class TextQueryParser {
 public:
  TextQueryParser(const std::string& text, const std::string& source, const Net& net)
      : text_(text), source_(source), net_(net) {
    lex();
  }

  TemporalFormula parse() {
    auto f = implication();
    if (peek().type != Token::Type::kEnd) fail(peek(), "unexpected '" + peek().text + "'");
    return f;
  }

  [[noreturn]] void fail_at(std::size_t at, const std::string& message) const {
    throw InputError(Diagnostic{source_, position_of_offset(text_, static_cast<std::ptrdiff_t>(at)),
                                "query", message, "the syntax: docs/queries.md"});
  }

 private:
  static constexpr int kMaxDepth = 500;

  void lex() {
    std::size_t i = 0;
    const auto n = text_.size();
    const auto word_char = [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    };
    while (i < n) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      Token t;
      t.at = i;
      if (text_.compare(i, 11, "is-fireable") == 0) {
        t.type = Token::Type::kWord;
        t.text = "is-fireable";
        i += 11;
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        t.type = Token::Type::kNumber;
        while (i < n && std::isdigit(static_cast<unsigned char>(text_[i]))) t.text += text_[i++];
      } else if (word_char(c)) {
        t.type = Token::Type::kWord;
        while (i < n && word_char(text_[i])) t.text += text_[i++];
      } else if (c == '"') {
        t.type = Token::Type::kQuoted;
        ++i;
        while (i < n && text_[i] != '"') t.text += text_[i++];
        if (i == n) fail_at(t.at, "a quoted name is not closed");
        ++i;
      } else {
        t.type = Token::Type::kSymbol;
        static const char* const kTwo[] = {"->", "&&", "||", "<=", ">=", "==", "!="};
        for (const auto* two : kTwo)
          if (text_.compare(i, 2, two) == 0) t.text = two;
        if (t.text.empty()) {
          if (std::string("()[],+<>=!").find(c) == std::string::npos)
            fail_at(i, std::string("unexpected character '") + c + "'");
          t.text = std::string(1, c);
        }
        i += t.text.size();
      }
      tokens_.push_back(std::move(t));
    }
    Token end;
    end.at = n;
    end.text = "the end";
    tokens_.push_back(end);
  }

  const Token& peek() const { return tokens_[next_]; }
  bool is(const char* text) const {
    const auto& t = peek();
    return (t.type == Token::Type::kSymbol || t.type == Token::Type::kWord) && t.text == text;
  }
  bool accept(const char* text) {
    if (!is(text)) return false;
    ++next_;
    return true;
  }
  void expect(const char* text) {
    if (!accept(text))
      fail(peek(), std::string("expected '") + text + "', found '" + peek().text + "'");
  }
  [[noreturn]] void fail(const Token& t, const std::string& message) const {
    fail_at(t.at, message);
  }

  static TemporalFormula node(K kind, std::vector<TemporalFormula> children) {
    TemporalFormula f;
    f.kind = kind;
    f.children = std::move(children);
    return f;
  }
  static TemporalFormula state(StateFormula s) {
    TemporalFormula f;
    f.state = std::move(s);
    return f;
  }

  struct Depth {
    explicit Depth(TextQueryParser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth) p_.fail(p_.peek(), "the formula is nested more than 500 deep");
    }
    ~Depth() { --p_.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
    TextQueryParser& p_;
  };

  TemporalFormula implication() {
    const Depth d(*this);
    auto left = disjunction();
    if (!accept("->")) return left;
    auto right = implication();
    return node(K::kOr, {node(K::kNot, {std::move(left)}), std::move(right)});
  }
  TemporalFormula disjunction() {
    std::vector<TemporalFormula> parts{conjunction()};
    while (accept("||") || accept("or")) parts.push_back(conjunction());
    return parts.size() == 1 ? std::move(parts.front()) : node(K::kOr, std::move(parts));
  }
  TemporalFormula conjunction() {
    std::vector<TemporalFormula> parts{until()};
    while (accept("&&") || accept("and")) parts.push_back(until());
    return parts.size() == 1 ? std::move(parts.front()) : node(K::kAnd, std::move(parts));
  }
  TemporalFormula until() {
    auto left = unary();
    if (inside_brackets_ || !accept("U")) return left;
    const Depth d(*this);
    return node(K::kUntil, {std::move(left), until()});
  }
  TemporalFormula unary() {
    const Depth d(*this);
    if (accept("!") || accept("not")) return node(K::kNot, {unary()});
    static const std::pair<const char*, std::pair<K, K>> kCtl[] = {
        {"EF", {K::kExistsPath, K::kFinally}}, {"AG", {K::kAllPaths, K::kGlobally}},
        {"AF", {K::kAllPaths, K::kFinally}},   {"EG", {K::kExistsPath, K::kGlobally}},
        {"EX", {K::kExistsPath, K::kNext}},    {"AX", {K::kAllPaths, K::kNext}}};
    for (const auto& [word, kinds] : kCtl)
      if (accept(word)) return node(kinds.first, {node(kinds.second, {unary()})});
    static const std::pair<const char*, K> kLtl[] = {
        {"F", K::kFinally}, {"G", K::kGlobally}, {"X", K::kNext}};
    for (const auto& [word, kind] : kLtl)
      if (accept(word)) return node(kind, {unary()});
    if (is("E") || is("A")) {
      const auto quantifier = peek().text == "E" ? K::kExistsPath : K::kAllPaths;
      ++next_;
      if (accept("[")) {  // CTL's E[φ U ψ], A[φ U ψ]
        const bool outer = std::exchange(inside_brackets_, true);
        auto before = implication();
        expect("U");
        inside_brackets_ = false;
        auto reach = implication();
        inside_brackets_ = outer;
        expect("]");
        return node(quantifier, {node(K::kUntil, {std::move(before), std::move(reach)})});
      }
      if (is("(")) return node(quantifier, {primary()});  // E (ψ), A (ψ): ψ in LTL
      fail(peek(), "expected '[' or '(' after the path quantifier");
    }
    return primary();
  }
  TemporalFormula primary() {
    if (accept("(")) {
      const bool outer = std::exchange(inside_brackets_, false);
      auto f = implication();
      inside_brackets_ = outer;
      expect(")");
      return f;
    }
    StateFormula s;
    if (accept("true")) return state(s);
    if (accept("false")) {
      s.kind = StateFormula::Kind::kFalse;
      return state(s);
    }
    if (accept("deadlock")) {  // no transition is enabled
      StateFormula any;
      any.kind = StateFormula::Kind::kFireable;
      for (std::uint32_t t = 0; t < net_.transition_count(); ++t) any.transitions.push_back(t);
      s.kind = StateFormula::Kind::kNot;
      s.children.push_back(std::move(any));
      return state(s);
    }
    if (accept("is-fireable")) {
      s.kind = StateFormula::Kind::kFireable;
      expect("(");
      do {
        s.transitions.push_back(transition(peek()));
        ++next_;
      } while (accept(","));
      expect(")");
      return state(s);
    }
    return state(comparison());
  }
  StateFormula comparison() {
    const auto& first = peek();
    const auto left = sum();
    static const char* const kCompare[] = {"<=", ">=", "==", "!=", "<", ">", "="};
    const char* op = nullptr;
    for (const auto* c : kCompare)
      if (!op && accept(c)) op = c;
    if (!op) {  // a bare place: it is marked
      if (left.places.size() != 1 || left.constant != 0)
        fail(first, "a token count needs a comparison (e.g. '" + first.text + " >= 1')");
      TokenSum one;
      one.constant = 1;
      return less_equal(one, left);
    }
    const auto right = sum();
    const std::string o = op;
    if (o == "<=") return less_equal(left, right);
    if (o == ">=") return less_equal(right, left);
    TokenSum shifted = left;
    if (o == "<") {
      ++shifted.constant;
      return less_equal(shifted, right);
    }
    if (o == ">") {
      shifted = right;
      ++shifted.constant;
      return less_equal(shifted, left);
    }
    StateFormula equal;
    equal.kind = StateFormula::Kind::kAnd;
    equal.children = {less_equal(left, right), less_equal(right, left)};
    if (o != "!=") return equal;
    StateFormula differ;
    differ.kind = StateFormula::Kind::kNot;
    differ.children.push_back(std::move(equal));
    return differ;
  }
  static StateFormula less_equal(TokenSum left, TokenSum right) {
    StateFormula s;
    s.kind = StateFormula::Kind::kLessEqual;
    s.left = std::move(left);
    s.right = std::move(right);
    return s;
  }
  TokenSum sum() {
    TokenSum s;
    do {
      const auto& t = peek();
      if (t.type == Token::Type::kNumber) {
        if (t.text.size() > 12) fail(t, "the number " + t.text + " is too large");
        s.constant += std::stoll(t.text);
      } else {
        s.places.push_back(place(t));
      }
      ++next_;
    } while (accept("+"));
    return s;
  }

  // A name: a place's (or transition's) id, else its unique PNML name.
  template <typename Find, typename Name>
  std::uint32_t lookup(const Token& t, const char* what, std::size_t count, Find find,
                       Name name) const {
    if (t.type != Token::Type::kWord && t.type != Token::Type::kQuoted)
      fail(t, std::string("expected a ") + what + ", found '" + t.text + "'");
    if (const auto id = find(t.text)) return *id;
    std::optional<std::uint32_t> found;
    for (std::uint32_t k = 0; k < count; ++k) {
      if (name(k) != t.text) continue;
      if (found) fail(t, std::string("more than one ") + what + " is named '" + t.text + "'");
      found = k;
    }
    if (!found) fail(t, std::string("the net has no ") + what + " '" + t.text + "'");
    return *found;
  }
  std::uint32_t place(const Token& t) const {
    return lookup(
        t, "place", net_.place_count(), [&](const std::string& s) { return net_.find_place(s); },
        [&](std::uint32_t k) -> const std::string& { return net_.place(k).name; });
  }
  std::uint32_t transition(const Token& t) const {
    return lookup(
        t, "transition", net_.transition_count(),
        [&](const std::string& s) { return net_.find_transition(s); },
        [&](std::uint32_t k) -> const std::string& { return net_.transition(k).name; });
  }

  const std::string& text_;
  const std::string& source_;
  const Net& net_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int depth_ = 0;
  bool inside_brackets_ = false;  // E[φ U ψ]: a bare U belongs to the brackets
};

bool has_free_path_operator(const TemporalFormula& f) {
  if (f.kind == K::kAllPaths || f.kind == K::kExistsPath) return false;
  if (f.kind == K::kNext || f.kind == K::kFinally || f.kind == K::kGlobally || f.kind == K::kUntil)
    return true;
  for (const auto& c : f.children)
    if (has_free_path_operator(c)) return true;
  return false;
}

}  // namespace

Query parse_text_query(const std::string& text, const std::string& source, const Net& net,
                       std::string id) {
  TextQueryParser parser(text, source, net);
  auto f = parser.parse();
  // LTL written without its quantifier (`G (P1 -> F P2)`) holds on every run.
  if (has_free_path_operator(f)) {
    TemporalFormula all;
    all.kind = K::kAllPaths;
    all.children.push_back(std::move(f));
    f = std::move(all);
  }
  std::string why;
  auto q = classify_formula(id.empty() ? std::string(text) : std::move(id), f, why);
  if (!q) parser.fail_at(0, why);
  return std::move(*q);
}

std::vector<Query> parse_text_queries(const std::string& text, const std::string& file,
                                      const Net& net) {
  if (const auto bad = invalid_utf8_at(text); bad >= 0)
    throw InputError(Diagnostic{file,
                                position_of_offset(text, bad),
                                "query",
                                "not UTF-8 text (byte " + std::to_string(bad + 1) + ")",
                                {}});
  std::vector<Query> queries;
  int line = 0;
  for (std::size_t start = 0, end = 0; start <= text.size(); start = end + 1) {
    ++line;
    end = std::min(text.find('\n', start), text.size());
    std::string body = text.substr(start, end - start);
    std::size_t column = 0;  // where `body` starts on its line
    if (const auto hash = body.find('#'); hash != std::string::npos) body.resize(hash);
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string id = file + ":" + std::to_string(line);
    if (const auto colon = body.find(':'); colon != std::string::npos) {
      id = body.substr(0, colon);
      id.erase(0, id.find_first_not_of(" \t"));
      id.erase(id.find_last_not_of(" \t") + 1);
      if (id.empty())
        throw InputError(Diagnostic{file, {line, 1}, "query", "a name before ':' is empty", {}});
      column = colon + 1;
      body = body.substr(colon + 1);
    }
    try {
      queries.push_back(parse_text_query(body, file, net, id));
    } catch (const InputError& e) {
      auto d = e.diagnostics().front();  // placed within the line: move it to the file's
      d.position = {line, d.position.column + static_cast<int>(column)};
      throw InputError(std::move(d));
    }
  }
  if (queries.empty())
    throw InputError(Diagnostic{file, {1, 1}, "query", "the file holds no query", {}});
  return queries;
}

std::vector<Query> read_queries(const std::string& path, const Net& net) {
  const auto text = read_text_file(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') return parse_mcc_queries(text, path, net);
  return parse_text_queries(text, path, net);
}

}  // namespace pfnav::petri
