#pragma once
// Questions about a net's behaviour, with witnesses and counterexamples as firing sequences
// (`pfnav fire` replays them):
// - reachability, by an on-the-fly search that stops at the first deciding marking: EF φ (some
//   reachable marking satisfies φ), AG φ (every one does), and the bound of a set of places (the
//   most tokens they hold together in a reachable marking);
// - CTL, by labelling the explored reachability graph (Clarke, Emerson & Sistla's fixpoints);
// - LTL, by the product of the graph with a Büchi automaton of the negated formula (Gerth, Peled,
//   Vardi & Wolper's tableau) and a search for an accepting cycle (Tarjan's SCCs).
// φ is a state formula: token-count sums and constants compared with <=, is-fireable, negation,
// conjunction, disjunction. Paths are maximal: a deadlock ends a path (CTL), and repeats forever
// (LTL), as the Model Checking Contest reads them. The contest's property XML is read by
// read_mcc_queries, the text syntax for people by parse_text_query (docs/queries.md).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pfnav/petri/net.hpp"

namespace pfnav::petri {

// A sum of token counts plus a constant.
struct TokenSum {
  std::vector<std::uint32_t> places;
  std::int64_t constant = 0;
  std::int64_t value(const Tokens* m) const;
};

struct StateFormula {
  enum class Kind { kTrue, kFalse, kNot, kAnd, kOr, kLessEqual, kFireable };
  Kind kind = Kind::kTrue;
  std::vector<StateFormula> children;      // kNot (one), kAnd, kOr
  TokenSum left, right;                    // kLessEqual: left <= right
  std::vector<std::uint32_t> transitions;  // kFireable: any of them is enabled
  bool holds(const Net& net, const Tokens* m) const;
};

// A temporal formula: CTL when every path operator stands right under a path quantifier, LTL
// when one quantifier stands at the top and only path operators below it.
struct TemporalFormula {
  enum class Kind {
    kState,       // `state`
    kNot,         // one child
    kAnd,         // children
    kOr,          // children
    kAllPaths,    // A: one child, a path formula
    kExistsPath,  // E: one child
    kNext,        // X: one child
    kFinally,     // F: one child
    kGlobally,    // G: one child
    kUntil,       // U: two children, before and reach
  };
  Kind kind = Kind::kState;
  StateFormula state;
  std::vector<TemporalFormula> children;
};

struct Query {
  enum class Kind { kExistsFinally, kAllGlobally, kBound, kCtl, kLtl };
  std::string id;
  Kind kind = Kind::kExistsFinally;
  StateFormula formula;                     // kExistsFinally, kAllGlobally
  std::vector<std::uint32_t> bound_places;  // kBound
  TemporalFormula temporal;                 // kCtl, kLtl
};

// The query a temporal formula asks: EF φ and AG φ of a state formula φ (also under negations)
// become reachability queries, searched on the fly; CTL and LTL otherwise. std::nullopt for a
// formula in neither logic (CTL*), with `why` set.
std::optional<Query> classify_formula(std::string id, const TemporalFormula& f, std::string& why);

// The contest's property XML (Property Dictionary format). InputError with file:line:col for
// malformed XML, an element outside the reachability fragment, or a place or transition the
// net does not have.
std::vector<Query> read_mcc_queries(const std::string& path, const Net& net);
std::vector<Query> parse_mcc_queries(const std::string& xml, const std::string& file,
                                     const Net& net);

// A query in the text syntax (docs/queries.md), e.g. `AG (P11 -> AF P2)`, `EF P6 && P11`,
// `G (P3 >= 1 -> F is-fireable(T5))`. `source` names it in errors (file:line:col).
Query parse_text_query(const std::string& text, const std::string& source, const Net& net,
                       std::string id = {});

// A file of queries: the contest's XML when it starts with '<', else text, one query per line
// (`name: formula`, or the formula alone, named by its line; `#` starts a comment).
std::vector<Query> read_queries(const std::string& path, const Net& net);
std::vector<Query> parse_text_queries(const std::string& text, const std::string& file,
                                      const Net& net);

struct QueryLimits {
  std::uint64_t max_states = 20'000'000;
  double max_seconds = 600;
  unsigned jobs = 1;  // threads of the exploration (the answers are the same for any)
};

struct QueryAnswer {
  enum class Verdict { kTrue, kFalse, kBound, kUnknown };
  Verdict verdict = Verdict::kUnknown;
  std::uint64_t bound = 0;  // kBound
  // The evidence, when there is one: the firing sequence from the initial marking to the marking
  // that decides (EF φ: φ holds there; AG φ: φ does not), and for a run that never ends (an LTL
  // counterexample, a CTL EG witness) the `cycle` fired from the trace's end back to it, forever.
  // An empty cycle after a trace that ends in a deadlock: the run stops there.
  bool found = false;
  bool run = false;  // the evidence is a run that never ends: `trace`, then `cycle` forever
  std::vector<std::uint32_t> trace;
  std::vector<std::uint32_t> cycle;
  std::uint64_t states = 0;  // markings visited
  double seconds = 0;
  std::string technique;       // how it was decided ("EXPLICIT", ...)
  std::string unknown_reason;  // kUnknown: the limit that stopped the search
};

QueryAnswer check_query(const Net& net, const Query& query, const QueryLimits& limits = {});
// All at once: one on-the-fly search checks each marking against every reachability query not yet
// decided; the CTL and LTL queries share one explored graph.
std::vector<QueryAnswer> check_queries(const Net& net, const std::vector<Query>& queries,
                                       const QueryLimits& limits = {});

}  // namespace pfnav::petri
