#include "pfnav/petri/state_space.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "transition_program.hpp"

namespace pfnav::petri {

namespace {

struct Overflow {
  std::uint32_t place;
  std::uint64_t value;
};

class Explorer {
 public:
  Explorer(const Net& net, const MarkingCodec& codec, const ExplorationLimits& limits,
           StateSpace& out)
      : net_(net), codec_(codec), limits_(limits), out_(out), program_(net, codec) {}

  // Returns an overflow when a field was too narrow (the caller widens and restarts).
  std::optional<Overflow> run() {
    const std::size_t P = net_.place_count();
    const std::size_t L = codec_.bytes();
    out_.store = std::make_unique<StateStore>(L);
    auto& store = *out_.store;
    const std::size_t W = codec_.words();
    current_.assign(W, 0);
    batch_.reset(W);
    if (!codec_.encode(net_.initial_marking().data(), current_.data())) {
      for (std::uint32_t p = 0; p < P; ++p) {
        if (net_.initial_marking()[p] > codec_.capacity(p)) {
          return Overflow{p, net_.initial_marking()[p]};
        }
      }
    }
    store.insert(bytes_of(current_.data()));
    out_.place_bound = net_.initial_marking();
    out_.transition_enabled.assign(net_.transition_count(), false);
    if (limits_.build_graph) out_.edge_start.push_back(0);

    // States are expanded a window at a time and their successors inserted together, in the
    // same order as one by one, so indices (and the graph) are those of a plain BFS.
    for (std::uint32_t i = 0; i < store.size();) {
      const auto end = static_cast<std::uint32_t>(
          std::min<std::size_t>(store.size(), std::size_t{i} + kWindow));
      successors_in_window_.clear();
      for (std::uint32_t v = i; v < end; ++v) {
        const std::size_t before = batch_.hashes.size();
        if (auto o = expand(v)) return o;
        successors_in_window_.push_back(batch_.hashes.size() - before);
      }
      flush_batch();
      i = end;
      if (over_limits()) return std::nullopt;
    }
    out_.states = store.size();
    return std::nullopt;
  }

 private:
  // The successors of one state, inserted together so that their cache misses overlap.
  struct Batch {
    std::size_t stride = 0;  // words per state
    std::vector<std::uint64_t> words;
    std::vector<std::uint64_t> hashes;
    void reset(std::size_t state_words) {
      stride = state_words;
      words.clear();
      hashes.clear();
    }
    // A copy of `state` to be edited in place.
    std::uint64_t* append(const std::uint64_t* state) {
      const std::size_t at = words.size();
      words.insert(words.end(), state, state + stride);
      return words.data() + at;
    }
    const std::uint8_t* state(std::size_t k) const { return bytes_of(words.data() + k * stride); }
  };

  static const std::uint8_t* bytes_of(const std::uint64_t* w) {
    return reinterpret_cast<const std::uint8_t*>(w);
  }

  static constexpr std::uint32_t kWindow = 32;

  // Queues the successors of state v's enabled transitions. Bounds are updated as successors
  // are made (every reachable marking but m0 is somebody's successor).
  std::optional<Overflow> expand(std::uint32_t v) {
    const std::size_t L = codec_.bytes();
    auto& store = *out_.store;
    std::uint64_t* state = current_.data();
    current_.back() = 0;  // the stored bytes may end inside the last word
    std::memcpy(state, store[v], L);
    std::uint64_t enabled = 0;
    const auto try_fire = [&](std::uint32_t t) -> std::optional<Overflow> {
      const auto& ct = program_.transitions[t];
      for (const auto& g : ct.guards) {
        if (!g.holds(state)) return std::nullopt;
      }
      ++enabled;
      out_.transition_enabled[t] = true;
      std::uint64_t* next = batch_.append(state);
      for (const auto& u : ct.updates) {
        auto& word = next[u.field.word];
        switch (u.kind) {
          case detail::Update::kAdd: {
            const std::uint64_t value = ((word >> u.field.shift) & u.field.mask) + u.amount;
            if (value > u.max) return Overflow{u.place, value};
            word += u.amount << u.field.shift;
            if (value > out_.place_bound[u.place]) out_.place_bound[u.place] = static_cast<Tokens>(value);
            break;
          }
          case detail::Update::kSubtract:
            word -= u.amount << u.field.shift;
            break;
          case detail::Update::kMoveGroupToken:
            word = (word & ~(u.field.mask << u.field.shift)) | (u.amount << u.field.shift);
            out_.place_bound[u.place] = std::max<Tokens>(out_.place_bound[u.place], 1);
            break;
          case detail::Update::kNone:
            break;
        }
      }
      batch_.hashes.push_back(store.hash(bytes_of(next)));
      return std::nullopt;
    };
    const auto try_triggered = [&](std::uint32_t place) -> std::optional<Overflow> {
      for (auto k = program_.trigger_start[place]; k < program_.trigger_start[place + 1]; ++k) {
        if (auto o = try_fire(program_.trigger_transitions[k])) return o;
      }
      return std::nullopt;
    };
    std::uint64_t tokens = program_.groups.size();
    for (const auto& g : program_.groups) {
      if (auto o = try_triggered(g.places[g.field.read(state)])) return o;
    }
    for (const auto& u : program_.ungrouped) {
      const auto value = u.field.read(state);
      tokens += value;
      if (value == 0) continue;
      if (auto o = try_triggered(u.place)) return o;
    }
    for (auto t : program_.source_transitions) {
      if (auto o = try_fire(t)) return o;
    }
    out_.max_tokens_in_marking = std::max(out_.max_tokens_in_marking, tokens);
    out_.firings += enabled;
    if (enabled == 0) {
      if (out_.deadlocks.size() < limits_.max_deadlocks_kept) {
        Marking m(net_.place_count());
        codec_.decode(state, m.data());
        out_.deadlocks.push_back(std::move(m));
      }
      ++out_.deadlock_count;
    }
    return std::nullopt;
  }

  // Software pipeline: the home slot of successor k+16 and the candidate state of k+8 are
  // fetched while k is inserted, so about sixteen cache misses are in flight at once.
  void flush_batch() {
    constexpr std::size_t kSlotAhead = 16, kCandidateAhead = 8;
    auto& store = *out_.store;
    const std::size_t n = batch_.hashes.size();
    std::size_t inserted = 0, state_end = 0, window_state = 0;
    const auto insert_next = [&] {
      while (inserted == state_end && window_state < successors_in_window_.size()) {
        if (window_state > 0 && limits_.build_graph) {
          out_.edge_start.push_back(out_.edge_target.size());
        }
        state_end += successors_in_window_[window_state++];
      }
      const auto index = store
                             .insert_hashed(batch_.state(inserted), batch_.hashes[inserted])
                             .first;
      if (limits_.build_graph) out_.edge_target.push_back(index);
      ++inserted;
    };
    for (std::size_t k = 0; k < n + kSlotAhead; ++k) {
      if (k < n) store.prefetch_slot(batch_.hashes[k]);
      if (k >= kCandidateAhead && k - kCandidateAhead < n) {
        store.prefetch_candidate(batch_.hashes[k - kCandidateAhead]);
      }
      if (k >= kSlotAhead && k - kSlotAhead < n) insert_next();
    }
    // Close the remaining states of the window (including those without successors).
    if (limits_.build_graph) {
      while (window_state < successors_in_window_.size()) {
        if (window_state > 0) out_.edge_start.push_back(out_.edge_target.size());
        state_end += successors_in_window_[window_state++];
      }
      out_.edge_start.push_back(out_.edge_target.size());
    }
    batch_.words.clear();
    batch_.hashes.clear();
  }

  bool over_limits() {
    const auto& store = *out_.store;
    if (store.size() > limits_.max_states) {
      stop("state limit " + std::to_string(limits_.max_states) + " reached");
      return true;
    }
    if (store.memory_bytes() + out_.graph_bytes() > limits_.max_memory_bytes) {
      stop("memory limit " + std::to_string(limits_.max_memory_bytes >> 20) +
                         " MiB reached");
      return true;
    }
    return false;
  }

  void stop(std::string reason) {
    out_.complete = false;
    out_.incomplete_reason = std::move(reason);
    out_.states = out_.store->size();
  }

  const Net& net_;
  const MarkingCodec& codec_;
  const ExplorationLimits& limits_;
  StateSpace& out_;
  detail::TransitionProgram program_;
  Batch batch_;
  std::vector<std::size_t> successors_in_window_;
  std::vector<std::uint64_t> current_;
};

}  // namespace

Marking StateSpace::marking(std::uint32_t state) const {
  Marking m(codec->place_count());
  std::vector<std::uint64_t> buffer(codec->words(), 0);
  std::memcpy(buffer.data(), (*store)[state], codec->bytes());
  codec->decode(buffer.data(), m.data());
  return m;
}

StateSpace explore(const Net& net, const LayoutHints& hints, const ExplorationLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> bounds = hints.bounds;
  bounds.resize(net.place_count(), std::numeric_limits<std::uint64_t>::max());
  StateSpace result;
  for (unsigned restarts = 0;; ++restarts) {
    result = StateSpace{};
    result.codec = std::make_unique<MarkingCodec>(net, bounds, hints.one_hot_groups);
    Explorer explorer(net, *result.codec, limits, result);
    const auto overflow = explorer.run();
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
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pfnav::petri
