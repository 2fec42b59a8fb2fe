#include "pfnav/petri/query.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/invariants.hpp"
#include "pfnav/petri/marking_codec.hpp"
#include "pfnav/petri/state_space.hpp"
#include "pfnav/petri/state_store.hpp"
#include "temporal_check.hpp"

namespace pfnav::petri {

std::int64_t TokenSum::value(const Tokens* m) const {
  std::int64_t v = constant;
  for (const auto p : places) v += m[p];
  return v;
}

namespace {

// One breadth-first search for several queries at once, riding on the explorer: each marking
// is checked against every query not yet decided as it is first reached; the search stops when
// all are decided or the space is exhausted.
class Search final : public ExplorationVisitor {
 public:
  // `caps[q]`: the structural bound of query q's places (a bound query stops once it is seen).
  Search(const Net& net, const std::vector<Query>& queries, std::vector<std::uint64_t> caps)
      : net_(net),
        queries_(queries),
        caps_(std::move(caps)),
        start_(std::chrono::steady_clock::now()) {}

  std::vector<QueryAnswer> run(const QueryLimits& limits, const LayoutHints& hints) {
    ExplorationLimits explore_limits;
    explore_limits.max_states = limits.max_states;
    explore_limits.max_seconds = limits.max_seconds;
    explore_limits.jobs = limits.jobs;
    explore_limits.build_graph = false;
    const auto space = explore(net_, hints, explore_limits, this);
    if (space.stopped_by_visitor) return answers_;
    if (!space.complete) return stop(space.incomplete_reason);
    // Every reachable marking seen: EF without a witness is false, AG without a
    // counterexample true, and a bound is the largest seen.
    for (std::size_t k = 0; k < queries_.size(); ++k) {
      auto& a = answers_[k];
      if (a.verdict != QueryAnswer::Verdict::kUnknown) continue;
      const auto kind = queries_[k].kind;
      settle(a, kind == Query::Kind::kBound           ? QueryAnswer::Verdict::kBound
                : kind == Query::Kind::kExistsFinally ? QueryAnswer::Verdict::kFalse
                                                      : QueryAnswer::Verdict::kTrue);
    }
    return answers_;
  }

  void restart() override {
    answers_.assign(queries_.size(), QueryAnswer{});
    for (auto& a : answers_) a.technique = "EXPLICIT";
    open_ = queries_.size();
    parent_.clear();
    via_.clear();
  }

  bool discovered(std::uint32_t index, std::uint32_t parent, std::uint32_t transition,
                  const Tokens* m) override {
    parent_.push_back(parent);
    via_.push_back(transition);
    for (std::size_t k = 0; k < queries_.size(); ++k) {
      auto& a = answers_[k];
      if (a.verdict != QueryAnswer::Verdict::kUnknown) continue;
      const auto& q = queries_[k];
      if (q.kind == Query::Kind::kBound) {
        std::uint64_t s = 0;
        for (const auto p : q.bound_places) s += m[p];
        a.bound = std::max(a.bound, s);
        if (a.bound >= caps_[k]) {
          a.technique = "EXPLICIT STRUCTURAL_BOUND";
          settle(a, QueryAnswer::Verdict::kBound);
        }
        continue;
      }
      // The marking that decides: φ for EF (a witness), ¬φ for AG (a counterexample).
      const bool h = q.formula.holds(net_, m);
      if (q.kind == Query::Kind::kExistsFinally ? !h : h) continue;
      for (std::uint32_t s = index; s != 0; s = parent_[s]) a.trace.push_back(via_[s]);
      std::reverse(a.trace.begin(), a.trace.end());
      a.found = true;
      settle(a, q.kind == Query::Kind::kExistsFinally ? QueryAnswer::Verdict::kTrue
                                                      : QueryAnswer::Verdict::kFalse);
    }
    return open_ > 0;
  }

 private:
  void settle(QueryAnswer& a, QueryAnswer::Verdict v) {
    a.verdict = v;
    a.states = parent_.size();
    a.seconds = elapsed();
    --open_;
  }
  std::vector<QueryAnswer> stop(const std::string& why) {
    for (auto& a : answers_) {
      if (a.verdict != QueryAnswer::Verdict::kUnknown) continue;
      a.unknown_reason = "stopped: " + why + " (" + std::to_string(parent_.size()) + " states)";
      a.states = parent_.size();
      a.seconds = elapsed();
    }
    return answers_;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  const Net& net_;
  const std::vector<Query>& queries_;
  std::vector<std::uint64_t> caps_;
  std::vector<std::uint32_t> parent_, via_;  // per state: its BFS parent and the transition
  std::vector<QueryAnswer> answers_;
  std::size_t open_ = 0;  // queries not yet decided
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

bool StateFormula::holds(const Net& net, const Tokens* m) const {
  switch (kind) {
    case Kind::kTrue:
      return true;
    case Kind::kFalse:
      return false;
    case Kind::kNot:
      return !children.front().holds(net, m);
    case Kind::kAnd:
      return std::all_of(children.begin(), children.end(),
                         [&](const StateFormula& c) { return c.holds(net, m); });
    case Kind::kOr:
      return std::any_of(children.begin(), children.end(),
                         [&](const StateFormula& c) { return c.holds(net, m); });
    case Kind::kLessEqual:
      return left.value(m) <= right.value(m);
    case Kind::kFireable:
      return std::any_of(transitions.begin(), transitions.end(),
                         [&](std::uint32_t t) { return is_enabled(net, m, t); });
  }
  return false;
}

namespace {

// The reachability queries, searched on the fly (all at once).
std::vector<QueryAnswer> search_reachability(const Net& net, const std::vector<Query>& queries,
                                             const QueryLimits& limits, const LayoutHints& hints,
                                             const InvariantSet& invariants) {
  // The structural bound of each bound query's places: the search may stop when it sees it.
  const auto bounds = structural_bounds(net, invariants);
  std::vector<std::uint64_t> caps(queries.size(), std::numeric_limits<std::uint64_t>::max());
  for (std::size_t k = 0; k < queries.size(); ++k) {
    if (queries[k].kind != Query::Kind::kBound) continue;
    std::uint64_t cap = 0;
    for (const auto p : queries[k].bound_places) {
      if (bounds[p] == std::numeric_limits<std::uint64_t>::max()) {
        cap = bounds[p];
        break;
      }
      cap += bounds[p];
    }
    caps[k] = cap;
  }
  Search search(net, queries, std::move(caps));
  return search.run(limits, hints);
}

// The CTL and LTL queries, on one explored graph.
std::vector<QueryAnswer> check_temporal(const Net& net, const std::vector<Query>& queries,
                                        const QueryLimits& limits, const LayoutHints& hints) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(limits.max_seconds));
  ExplorationLimits explore_limits;
  explore_limits.max_states = limits.max_states;
  explore_limits.max_seconds = limits.max_seconds;
  explore_limits.jobs = limits.jobs;
  const auto space = explore(net, hints, explore_limits);
  std::vector<QueryAnswer> answers(queries.size());
  if (!space.complete) {
    for (auto& a : answers) {
      a.unknown_reason = "the reachability graph is needed and " + space.incomplete_reason;
      a.states = space.states;
    }
    return answers;
  }
  const detail::Graph graph(net, space, deadline);
  for (std::size_t k = 0; k < queries.size(); ++k) {
    auto& a = answers[k];
    try {
      a = queries[k].kind == Query::Kind::kCtl
              ? detail::check_ctl(graph, queries[k].temporal)
              : detail::check_ltl(graph, queries[k].temporal, limits.max_states, deadline);
    } catch (const detail::TimeLimit&) {
      a = QueryAnswer{};
      a.unknown_reason = "stopped at the time limit";
    }
    if (a.states == 0) a.states = space.states;
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return answers;
}

}  // namespace

std::vector<QueryAnswer> check_queries(const Net& net, const std::vector<Query>& queries,
                                       const QueryLimits& limits) {
  const auto invariants = p_invariants(net);
  const auto hints = layout_from_invariants(net, invariants.vectors);
  std::vector<Query> reachability, temporal;
  std::vector<std::size_t> reachability_at, temporal_at;
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const bool graph_needed =
        queries[k].kind == Query::Kind::kCtl || queries[k].kind == Query::Kind::kLtl;
    (graph_needed ? temporal : reachability).push_back(queries[k]);
    (graph_needed ? temporal_at : reachability_at).push_back(k);
  }
  std::vector<QueryAnswer> answers(queries.size());
  if (!reachability.empty()) {
    auto found = search_reachability(net, reachability, limits, hints, invariants);
    for (std::size_t k = 0; k < found.size(); ++k)
      answers[reachability_at[k]] = std::move(found[k]);
  }
  if (!temporal.empty()) {
    auto found = check_temporal(net, temporal, limits, hints);
    for (std::size_t k = 0; k < found.size(); ++k) answers[temporal_at[k]] = std::move(found[k]);
  }
  return answers;
}

QueryAnswer check_query(const Net& net, const Query& query, const QueryLimits& limits) {
  return check_queries(net, {query}, limits).front();
}

}  // namespace pfnav::petri
