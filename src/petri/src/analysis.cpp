#include "pfnav/petri/analysis.hpp"

#include <chrono>
#include <limits>
#include <new>

#include "pfnav/petri/marking_codec.hpp"

namespace pfnav::petri {

namespace {

constexpr auto kUnknownBound = std::numeric_limits<std::uint64_t>::max();

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool all_bounded(const std::vector<std::uint64_t>& bounds) {
  for (auto b : bounds) {
    if (b == kUnknownBound) return false;
  }
  return true;
}

void fill_from_coverability(const Net& net, const CoverabilityResult& c, AnalysisReport& r) {
  r.method = "coverability";
  r.complete = c.complete;
  r.incomplete_reason = c.incomplete_reason;
  r.markings = c.nodes;
  r.bounded = false;
  for (std::uint32_t p = 0; p < net.place_count(); ++p) {
    if (c.unbounded_place[p]) r.unbounded_places.push_back(p);
  }
  bool all_enabled = true;
  for (std::uint32_t t = 0; t < net.transition_count(); ++t) {
    if (!c.transition_enabled[t]) {
      r.dead_transitions.push_back(t);
      all_enabled = false;
    }
  }
  r.quasi_live = all_enabled;
  r.reversible = std::nullopt;
}

void fill_from_state_space(const Net& net, const StateSpace& s, AnalysisReport& r) {
  r.complete = s.complete;
  r.incomplete_reason = s.incomplete_reason;
  r.markings = s.states;
  r.firings = s.firings;
  r.state_bits = s.codec->bits();
  r.state_bytes = s.codec->bytes();
  r.one_hot_groups = s.codec->group_count();
  r.store_bytes = s.store_bytes();
  r.graph_bytes = s.graph_bytes();
  r.exploration_seconds = s.seconds;
  r.deadlocks = s.deadlocks;
  r.place_bound = s.place_bound;
  if (!s.complete) return;
  r.bounded = true;
  std::uint64_t bound = 0;
  for (auto b : s.place_bound) bound = std::max<std::uint64_t>(bound, b);
  r.bound = bound;
  r.max_tokens_in_marking = s.max_tokens_in_marking;
  r.deadlock_count = s.deadlock_count;
  bool quasi = true;
  for (std::uint32_t t = 0; t < net.transition_count(); ++t) {
    if (!s.transition_enabled[t]) {
      r.dead_transitions.push_back(t);
      quasi = false;
    }
  }
  r.quasi_live = quasi;
  if (!s.graph) return;
  const auto scc_start = std::chrono::steady_clock::now();
  const auto scc = analyse_components(net, s);
  r.components_seconds = seconds_since(scc_start);
  r.live = scc.live;
  r.reversible = scc.reversible;
  r.home_marking_count = scc.home_marking_count;
  for (auto v : scc.home_markings) r.home_markings.push_back(s.marking(v));
  r.markings_reaching_initial = scc.states_reaching_initial;
  for (std::uint32_t t = 0; t < net.transition_count(); ++t) {
    if (!scc.transition_live[t]) r.not_live_transitions.push_back(t);
  }
}

AnalysisReport analyse_unclocked(const Net& net, const AnalysisOptions& options) {
  AnalysisReport r;
  r.p_invariants = p_invariants(net, options.invariants);
  r.t_invariants = t_invariants(net, options.invariants);
  r.structure = structural_properties(net, r.p_invariants, r.t_invariants);
  r.structural_bound = structural_bounds(net, r.p_invariants);

  LayoutHints hints = layout_from_invariants(net, r.p_invariants.vectors);
  // The graphs are where the memory goes: when the machine has less than the limit allowed,
  // the structural results stand and the report says the graph is incomplete (exit 3).
  const auto out_of_memory = [&](const char* phase) {
    r.complete = false;
    r.incomplete_reason = std::string("out of memory while building the ") + phase +
                          " (lower --max-memory, or --no-graph)";
    return r;
  };
  if (!all_bounded(r.structural_bound)) {
    // No invariant proves boundedness: let Karp–Miller decide before exploring.
    try {
      const auto cover = coverability(net, options.max_coverability_nodes);
      if (cover.complete && !cover.bounded) {
        fill_from_coverability(net, cover, r);
        return r;
      }
      if (cover.complete) {
        for (std::size_t p = 0; p < net.place_count(); ++p) hints.bounds[p] = cover.place_bound[p];
      }
    } catch (const std::bad_alloc&) {
      return out_of_memory("coverability graph");
    }
  }
  try {
    const auto space = explore(net, hints, options.exploration);
    fill_from_state_space(net, space, r);
  } catch (const std::bad_alloc&) {
    return out_of_memory("reachability graph");
  }
  return r;
}

}  // namespace

AnalysisReport analyse(const Net& net, const AnalysisOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto r = analyse_unclocked(net, options);
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace pfnav::petri
