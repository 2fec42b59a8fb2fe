#pragma once
// The successors of one packed state, made by word operations (TransitionProgram), with what the
// expansions have seen on the way: place bounds, transitions enabled, deadlocks. One Expander per
// thread; the sequential and the parallel explorer share it.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "pfnav/petri/marking_codec.hpp"
#include "pfnav/petri/net.hpp"
#include "pfnav/petri/state_store.hpp"
#include "transition_program.hpp"

namespace pfnav::petri::detail {

// A field too narrow for a value a firing made (the explorer widens it and restarts).
struct Overflow {
  std::uint32_t place;
  std::uint64_t value;
};

// Successor states, packed one after another (words of the codec), with their hashes and, for a
// visitor, the state and transition each came from.
struct SuccessorBatch {
  std::size_t stride = 0;  // words per state
  std::size_t used = 0;    // words in use
  std::vector<std::uint64_t> words;
  std::vector<std::uint64_t> hashes;
  std::vector<std::uint32_t> parents, transitions;

  void reset(std::size_t state_words) {
    stride = state_words;
    used = 0;
    hashes.clear();
    parents.clear();
    transitions.clear();
  }
  std::size_t size() const { return hashes.size(); }
  // A copy of `state` to be edited in place.
  std::uint64_t* append(const std::uint64_t* state) {
    const std::size_t at = used;
    used += stride;
    if (used > words.size()) words.resize(2 * used);
    std::uint64_t* out = words.data() + at;
    for (std::size_t w = 0; w < stride; ++w) out[w] = state[w];
    return out;
  }
  const std::uint8_t* state(std::size_t k) const {
    return reinterpret_cast<const std::uint8_t*>(words.data() + k * stride);
  }
};

// What a thread's expansions saw; merged over threads in state order.
struct ExpansionTally {
  std::vector<Tokens> place_bound;
  std::vector<std::uint8_t> ever_enabled;  // bytes, not vector<bool>: set once per firing
  std::uint64_t firings = 0;
  std::uint64_t max_tokens_in_marking = 0;
  std::uint64_t deadlock_count = 0;
  std::vector<std::pair<std::uint32_t, Marking>> deadlocks;  // (state, marking), the first few
};

class Expander {
 public:
  Expander(const Net& net, const MarkingCodec& codec, const TransitionProgram& program,
           std::size_t max_deadlocks_kept, bool record_origins);

  // Appends the successors of state `v`, whose packed bytes are `bytes`, to `batch` (hashed by
  // `store`). Bounds are updated as successors are made: every reachable marking but m0 is
  // somebody's successor.
  std::optional<Overflow> expand(std::uint32_t v, const std::uint8_t* bytes,
                                 const StateStore& store, SuccessorBatch& batch);

  ExpansionTally tally;

 private:
  std::optional<Overflow> try_fire(std::uint32_t t);
  std::optional<Overflow> try_triggered(std::uint32_t place);

  const Net& net_;
  const MarkingCodec& codec_;
  const TransitionProgram& program_;
  std::size_t max_deadlocks_kept_;
  bool record_origins_;
  std::vector<std::uint64_t> current_;         // the state being expanded, word-aligned
  std::vector<std::uint64_t> implied_values_;  // of the state being expanded
  // Of the expansion in progress.
  std::uint32_t source_ = 0;
  std::uint64_t enabled_ = 0;
  const StateStore* store_ = nullptr;
  SuccessorBatch* batch_ = nullptr;
};

}  // namespace pfnav::petri::detail
