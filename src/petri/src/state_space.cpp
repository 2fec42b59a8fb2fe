#include "pfnav/petri/state_space.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "pfnav/petri/invariants.hpp"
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
           StateSpace& out, ExplorationVisitor* visitor)
      : net_(net),
        codec_(codec),
        limits_(limits),
        out_(out),
        visitor_(visitor),
        program_(net, codec),
        start_(std::chrono::steady_clock::now()) {}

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
        if (!codec_.grouped(p) && !codec_.implied(p) &&
            net_.initial_marking()[p] > codec_.capacity(p)) {
          return Overflow{p, net_.initial_marking()[p]};
        }
      }
      // Groups and implied places come from invariants that m0 satisfies by construction.
      throw std::logic_error("the initial marking does not fit the layout its invariants gave");
    }
    store.insert(bytes_of(current_.data()));
    if (visitor_) {
      visitor_->restart();
      marking_.assign(P, 0);
      if (!visitor_->discovered(0, 0, ExplorationVisitor::kNoTransition,
                                net_.initial_marking().data())) {
        stop_by_visitor();
        return std::nullopt;
      }
    }
    out_.place_bound = net_.initial_marking();
    ever_enabled_.assign(net_.transition_count(), 0);
    implied_values_.assign(program_.implied.size(), 0);
    if (limits_.build_graph) out_.edge_start.push_back(0);

    // States are expanded a window at a time and their successors inserted together, in the
    // same order as one by one, so indices (and the graph) are those of a plain BFS.
    for (std::uint32_t i = 0; i < store.size();) {
      const auto end =
          static_cast<std::uint32_t>(std::min<std::size_t>(store.size(), std::size_t{i} + kWindow));
      successors_in_window_.clear();
      for (std::uint32_t v = i; v < end; ++v) {
        const std::size_t before = batch_.hashes.size();
        if (auto o = expand(v)) return o;
        successors_in_window_.push_back(batch_.hashes.size() - before);
      }
      if (!flush_batch()) {
        stop_by_visitor();
        return std::nullopt;
      }
      i = end;
      if (over_limits()) return std::nullopt;
    }
    finish();
    return std::nullopt;
  }

 private:
  // The successors of one state, inserted together so that their cache misses overlap.
  struct Batch {
    std::size_t stride = 0;  // words per state
    std::vector<std::uint64_t> words;
    std::vector<std::uint64_t> hashes;
    std::vector<std::uint32_t> parents, transitions;  // filled for a visitor only
    void reset(std::size_t state_words) {
      stride = state_words;
      used = 0;
      hashes.clear();
      parents.clear();
      transitions.clear();
    }
    // A copy of `state` to be edited in place.
    std::uint64_t* append(const std::uint64_t* state) {
      const std::size_t at = used;
      used += stride;
      if (used > words.size()) words.resize(2 * used);
      std::uint64_t* out = words.data() + at;
      for (std::size_t w = 0; w < stride; ++w) out[w] = state[w];
      return out;
    }
    std::size_t used = 0;
    const std::uint8_t* state(std::size_t k) const { return bytes_of(words.data() + k * stride); }
  };

  static const std::uint8_t* bytes_of(const std::uint64_t* w) {
    return reinterpret_cast<const std::uint8_t*>(w);
  }

  static constexpr std::uint32_t kWindow = 128;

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
      const auto& r = program_.ranges[t];
      for (auto k = r.guard_begin; k < r.guard_end; ++k) {
        if (!program_.guards[k].holds(state)) return std::nullopt;
      }
      for (auto k = r.implied_begin; k < r.implied_end; ++k) {
        const auto& g = program_.implied_guards[k];
        if (implied_values_[g.implied] < g.weight) return std::nullopt;
      }
      ++enabled;
      ever_enabled_[t] = 1;
      std::uint64_t* next = batch_.append(state);
      for (auto k = r.update_begin; k < r.update_end; ++k) {
        const auto& u = program_.updates[k];
        auto& word = next[u.field.word];
        switch (u.kind) {
          case detail::Update::kAdd: {
            const std::uint64_t value = ((word >> u.field.shift) & u.field.mask) + u.amount;
            if (value > u.max) return Overflow{u.place, value};
            word += u.amount << u.field.shift;
            if (value > out_.place_bound[u.place])
              out_.place_bound[u.place] = static_cast<Tokens>(value);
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
      if (visitor_) {
        batch_.parents.push_back(v);
        batch_.transitions.push_back(t);
      }
      return std::nullopt;
    };
    const auto try_triggered = [&](std::uint32_t place) -> std::optional<Overflow> {
      for (auto k = program_.trigger_start[place]; k < program_.trigger_start[place + 1]; ++k) {
        if (auto o = try_fire(program_.trigger_transitions[k])) return o;
      }
      return std::nullopt;
    };
    std::uint64_t tokens = program_.groups.size();
    // Every implied value first: a transition an implied place triggers may be guarded by
    // another implied place, whose value must be this state's, not the last one's.
    for (std::size_t i = 0; i < program_.implied.size(); ++i) {
      const auto& ip = program_.implied[i];
      const auto value = ip.value(state);
      implied_values_[i] = value;
      tokens += value;
      if (value > out_.place_bound[ip.place])
        out_.place_bound[ip.place] = static_cast<Tokens>(value);
    }
    for (std::size_t i = 0; i < program_.implied.size(); ++i) {
      if (implied_values_[i] == 0) continue;
      if (auto o = try_triggered(program_.implied[i].place)) return o;
    }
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

  // Software pipeline: the home slot of the successor 32 ahead and the candidate state of the
  // one 16 ahead are fetched while the current one is inserted, so many cache misses are in
  // flight at once. Insertion keeps batch order: indices are those of a plain BFS. False: the
  // visitor stopped the exploration.
  bool flush_batch() {
    constexpr std::size_t kSlotAhead = 32, kCandidateAhead = 16;
    auto& store = *out_.store;
    const std::size_t n = batch_.hashes.size();
    if (probes_.size() < n) probes_.resize(2 * n);
    index_of_.resize(n);
    for (std::size_t k = 0; k < n + kSlotAhead; ++k) {
      if (k < n) store.prefetch_slot(batch_.hashes[k]);
      if (k >= kCandidateAhead && k - kCandidateAhead < n) {
        probes_[k - kCandidateAhead] = store.probe_ahead(batch_.hashes[k - kCandidateAhead]);
      }
      if (k >= kSlotAhead && k - kSlotAhead < n) {
        const auto at = k - kSlotAhead;
        const auto [index, fresh] =
            store.insert_from(batch_.state(at), batch_.hashes[at], probes_[at]);
        index_of_[at] = index;
        if (visitor_ && fresh) {
          codec_.decode(reinterpret_cast<const std::uint64_t*>(batch_.state(at)), marking_.data());
          if (!visitor_->discovered(index, batch_.parents[at], batch_.transitions[at],
                                    marking_.data())) {
            return false;
          }
        }
      }
    }
    if (limits_.build_graph) {
      std::size_t k = 0;
      for (const auto count : successors_in_window_) {
        out_.edge_target.append(index_of_.data() + k, index_of_.data() + k + count);
        k += count;
        out_.edge_start.push_back(out_.edge_target.size());
      }
    }
    batch_.reset(batch_.stride);
    return true;
  }

  bool over_limits() {
    const auto& store = *out_.store;
    if (store.size() > limits_.max_states) {
      stop("state limit " + std::to_string(limits_.max_states) + " reached");
      return true;
    }
    if (store.memory_bytes() + out_.graph_bytes() > limits_.max_memory_bytes) {
      stop("memory limit " + std::to_string(limits_.max_memory_bytes >> 20) + " MiB reached");
      return true;
    }
    if (limits_.max_seconds > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >
            limits_.max_seconds) {
      char text[64];
      std::snprintf(text, sizeof text, "time limit %g s reached", limits_.max_seconds);
      stop(text);
      return true;
    }
    return false;
  }

  void stop_by_visitor() {
    out_.stopped_by_visitor = true;
    stop("stopped by the search");
  }

  void stop(std::string reason) {
    out_.complete = false;
    out_.incomplete_reason = std::move(reason);
    finish();
  }

  void finish() {
    out_.states = out_.store->size();
    out_.transition_enabled.assign(ever_enabled_.begin(), ever_enabled_.end());
  }

  const Net& net_;
  const MarkingCodec& codec_;
  const ExplorationLimits& limits_;
  StateSpace& out_;
  ExplorationVisitor* visitor_;  // null: nobody watches (the hot path skips every visitor step)
  std::vector<Tokens> marking_;  // a discovered state, decoded for the visitor
  detail::TransitionProgram program_;
  std::chrono::steady_clock::time_point start_;
  Batch batch_;
  std::vector<std::size_t> successors_in_window_;
  std::vector<StateStore::Probe> probes_;
  std::vector<std::uint32_t> index_of_;
  std::vector<std::uint8_t> ever_enabled_;
  std::vector<std::uint64_t> implied_values_;  // of the state being expanded  // bytes, not
                                               // vector<bool>: set once per firing
  std::vector<std::uint64_t> current_;
};

}  // namespace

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
    Explorer explorer(net, *result.codec, limits, result, visitor);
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
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pfnav::petri
