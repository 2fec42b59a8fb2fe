#include "pfnav/petri/state_space.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include "exploration_run.hpp"
#include "pfnav/petri/invariants.hpp"

namespace pfnav::petri {

LayoutHints layout_from_invariants(const Net& net,
                                   const std::vector<std::vector<std::int64_t>>& p_invariants) {
  InvariantSet set;
  set.vectors = p_invariants;
  LayoutHints h;
  h.bounds = structural_bounds(net, set);
  h.one_hot_groups = one_hot_groups(net, p_invariants);
  h.implied = implied_places(net, p_invariants, h.one_hot_groups, h.bounds);
  return h;
}

Marking StateSpace::marking(std::uint32_t state) const {
  Marking m(codec->place_count());
  std::vector<std::uint64_t> buffer(codec->words(), 0);
  std::memcpy(buffer.data(), (*store)[state], codec->bytes());
  codec->decode(buffer.data(), m.data());
  return m;
}

StateSpace explore(const Net& net, const LayoutHints& hints, const ExplorationLimits& limits,
                   ExplorationVisitor* visitor) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> bounds = hints.bounds;
  bounds.resize(net.place_count(), std::numeric_limits<std::uint64_t>::max());
  StateSpace result;
  for (unsigned restarts = 0;; ++restarts) {
    result = StateSpace{};
    // After a widening restart the implied places stay: they never overflow.
    result.codec = std::make_unique<MarkingCodec>(net, bounds, hints.one_hot_groups, hints.implied);
    detail::ExplorationRun run(net, *result.codec, limits, result, visitor);
    const auto overflow = limits.jobs > 1 ? detail::explore_in_parallel(run, limits.jobs)
                                          : detail::explore_sequentially(run);
    result.layout_restarts = restarts;
    if (!overflow) break;
    // A place outgrew its field: give it room for four times the value seen, then restart.
    // Bounded places settle after a few rounds; a field of 32 bits that still overflows means
    // the token range itself is exhausted.
    const auto p = overflow->place;
    if (result.codec->width(p) >= 32 || result.codec->grouped(p)) {
      result.complete = false;
      result.incomplete_reason = "place '" + net.place(p).id + "' exceeds the token range";
      break;
    }
    bounds[p] = std::min<std::uint64_t>(std::numeric_limits<Tokens>::max(),
                                        std::max<std::uint64_t>(overflow->value * 4, 3));
  }
  result.graph = limits.build_graph && result.complete;
  if (!result.graph) {
    result.edge_start = {};
    result.edge_target = {};
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pfnav::petri
