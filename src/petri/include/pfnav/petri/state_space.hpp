#pragma once
// Explicit breadth-first exploration of the reachability graph over a compact state store.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pfnav/petri/growable_array.hpp"
#include "pfnav/petri/marking_codec.hpp"
#include "pfnav/petri/net.hpp"
#include "pfnav/petri/state_store.hpp"

namespace pfnav::petri {

struct ExplorationLimits {
  std::uint64_t max_states = 100'000'000;
  std::uint64_t max_memory_bytes = std::uint64_t{16} << 30;  // store + graph
  bool build_graph = true;  // keep the edges (needed for liveness and reversibility)
  std::size_t max_deadlocks_kept = 10;
  double max_seconds = 0;  // 0: no time limit
  // Threads. The states, their numbering and the graph are the same for any number (the
  // parallel explorer numbers each round's new states in the sequential order).
  unsigned jobs = 1;
};

// What the codec may assume: per-place bounds (UINT64_MAX = unknown) and one-hot groups, both
// proven from P-invariants (or from a coverability graph).
struct LayoutHints {
  std::vector<std::uint64_t> bounds;
  std::vector<std::vector<std::uint32_t>> one_hot_groups;
  std::vector<ImpliedPlace> implied;
};

// Every compression the P-invariants prove: bounds, one-hot groups, implied places.
LayoutHints layout_from_invariants(const Net& net,
                                   const std::vector<std::vector<std::int64_t>>& p_invariants);

struct StateSpace {
  bool complete = true;
  std::string incomplete_reason;
  std::uint64_t states = 0;
  std::uint64_t firings = 0;  // (reachable marking, enabled transition) pairs
  std::vector<Tokens> place_bound;
  std::uint64_t max_tokens_in_marking = 0;
  std::uint64_t deadlock_count = 0;
  std::vector<Marking> deadlocks;        // the first few
  std::vector<bool> transition_enabled;  // enabled in some reachable marking
  bool graph = false;                    // edges below are filled
  // CSR: the edges of state i are [edge_start[i], edge_start[i+1]).
  detail::GrowableArray<std::uint64_t> edge_start;
  detail::GrowableArray<std::uint32_t> edge_target;
  std::unique_ptr<MarkingCodec> codec;
  std::unique_ptr<StateStore> store;
  unsigned layout_restarts = 0;  // fields widened after an overflow
  bool stopped_by_visitor = false;
  double seconds = 0;

  Marking marking(std::uint32_t state) const;
  std::size_t store_bytes() const { return store ? store->memory_bytes() : 0; }
  std::size_t graph_bytes() const { return edge_start.bytes() + edge_target.bytes(); }
};

// Sees each marking when the exploration first reaches it, so that a search can decide on the
// fly and stop early; the exploration's order is breadth-first, so the parent chain of a marking
// is a shortest firing sequence to it.
class ExplorationVisitor {
 public:
  static constexpr std::uint32_t kNoTransition = 0xFFFFFFFFu;
  virtual ~ExplorationVisitor() = default;
  // The exploration starts (again, after a field was widened): forget what was seen.
  virtual void restart() = 0;
  // A marking seen for the first time, reached from state `parent` by firing `transition` (m0:
  // index and parent 0, kNoTransition). Returning false stops the exploration.
  virtual bool discovered(std::uint32_t index, std::uint32_t parent, std::uint32_t transition,
                          const Tokens* marking) = 0;
};

// With a visitor that stops it, the result is incomplete with `stopped_by_visitor` set.
StateSpace explore(const Net& net, const LayoutHints& hints, const ExplorationLimits& limits,
                   ExplorationVisitor* visitor = nullptr);

}  // namespace pfnav::petri
