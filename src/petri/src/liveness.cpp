#include "pfnav/petri/liveness.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "pfnav/petri/firing.hpp"
#include "pfnav/petri/page_buffer.hpp"

namespace pfnav::petri {

namespace {

constexpr std::uint32_t kDone = 0xFFFFFFFFu, kInFirstBottom = 0xFFFFFFFEu;
constexpr std::uint64_t kPrefetchEdges = 4;

// The transitions still possibly live, narrowed by each bottom SCC as Tarjan completes it: a
// transition stays live only if some marking of every bottom SCC enables it.
class LiveTransitions {
 public:
  LiveTransitions(const Net& net, const StateSpace& g)
      : net_(net),
        g_(g),
        live_(net.transition_count(), 1),
        found_(net.transition_count(), 0),
        words_(g.codec->words(), 0),
        tokens_(net.place_count(), 0),
        remaining_(net.transition_count()) {}

  void begin_bottom() {
    std::fill(found_.begin(), found_.end(), 0);
    unfound_ = remaining_;
  }
  // Called for each marking of the bottom SCC being completed.
  void visit(std::uint32_t state) {
    if (unfound_ == 0) return;  // every transition still live is enabled somewhere already
    std::memcpy(words_.data(), (*g_.store)[state], g_.codec->bytes());
    g_.codec->decode(words_.data(), tokens_.data());
    for (std::size_t t = 0; t < live_.size(); ++t) {
      if (live_[t] && !found_[t] && is_enabled(net_, tokens_.data(), t)) {
        found_[t] = 1;
        --unfound_;
      }
    }
  }
  void end_bottom() {
    for (std::size_t t = 0; t < live_.size(); ++t) {
      if (live_[t] && !found_[t]) {
        live_[t] = 0;
        --remaining_;
      }
    }
  }
  std::vector<bool> live() const { return {live_.begin(), live_.end()}; }

 private:
  const Net& net_;
  const StateSpace& g_;
  std::vector<std::uint8_t> live_, found_;
  std::vector<std::uint64_t> words_;
  std::vector<Tokens> tokens_;
  std::size_t remaining_;
  std::size_t unfound_ = 0;
};

// The states that reach state 0, by sweeps over the forward edges alternately from the last
// state down and from the first up, each marking a state one of whose successors is marked,
// until a sweep marks nothing. Every read is sequential but the bitset's, which fits in the
// cache (a bit a state), so a sweep costs a pass over the edges at memory speed — a fraction of
// one depth-first search on a large graph. Breadth-first numbering makes few sweeps enough
// (1-20 on the contest's nets); after `max_sweeps` it gives up (nullopt).
std::optional<std::vector<std::uint64_t>> states_reaching_state0(const StateSpace& g,
                                                                 unsigned max_sweeps) {
  const auto n = static_cast<std::uint32_t>(g.states);
  std::vector<std::uint64_t> reach((std::size_t{n} + 63) / 64, 0);
  const auto marked = [&](std::uint32_t v) { return (reach[v >> 6] >> (v & 63)) & 1; };
  reach[0] = 1;
  bool changed = true;
  for (unsigned sweep = 0; changed; ++sweep) {
    if (sweep == max_sweeps) return std::nullopt;
    changed = false;
    const bool upwards = sweep % 2 == 1;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t v = upwards ? k : n - 1 - k;
      if (marked(v)) continue;
      for (auto e = g.edge_start[v]; e < g.edge_start[v + 1]; ++e) {
        if (marked(g.edge_target[e])) {
          reach[v >> 6] |= std::uint64_t{1} << (v & 63);
          changed = true;
          break;
        }
      }
    }
  }
  return reach;
}

// Iterative Tarjan over the states not yet numbered kDone. `number` holds 0 for unvisited; a
// completed component calls complete(root, bottom, members), where members(f) calls f on each
// of its states and must set their number to kDone or kInFirstBottom. A component is bottom iff
// no edge leaves it: an edge to a state still on the stack stays inside (that state's root is
// an ancestor, so both reach each other), an edge to a completed state leaves, and a child that
// completes its own component makes its parent's edge leave.
//
// Per edge the pass reads one word of `number` at random; those reads are the cost on large
// graphs, so the array sits on huge pages and the targets a few edges ahead are prefetched. A
// state's low link lives in its call frame: it is never read once the state returns.
template <typename Complete>
void tarjan(const StateSpace& g, std::uint32_t* number, Complete&& complete) {
  const auto n = static_cast<std::uint32_t>(g.states);
  std::vector<std::uint32_t> stack;
  struct Frame {
    std::uint32_t v;
    std::uint32_t low;
    std::uint64_t edge;
    bool leaves;  // an edge from v's subtree leaves v's component
  };
  std::vector<Frame> call;
  std::uint32_t next_number = 1;
  const auto enter = [&](std::uint32_t v) {
    const auto e = g.edge_start[v];
    for (auto k = e; k < std::min(e + kPrefetchEdges, g.edge_start[v + 1]); ++k) {
      __builtin_prefetch(&number[g.edge_target[k]]);
    }
    number[v] = next_number;
    call.push_back({v, next_number++, e, false});
    stack.push_back(v);
  };
  for (std::uint32_t root = 0; root < n; ++root) {
    if (number[root] != 0) continue;
    enter(root);
    while (!call.empty()) {
      auto& f = call.back();
      const auto edge_end = g.edge_start[f.v + 1];
      if (f.edge < edge_end) {
        if (f.edge + kPrefetchEdges < edge_end) {
          __builtin_prefetch(&number[g.edge_target[f.edge + kPrefetchEdges]]);
        }
        const std::uint32_t w = g.edge_target[f.edge++];
        const std::uint32_t nw = number[w];
        if (nw == 0) {
          enter(w);
        } else if (nw < kInFirstBottom) {
          f.low = std::min(f.low, nw);
        } else {
          f.leaves = true;
        }
        continue;
      }
      const Frame done = f;
      call.pop_back();
      const bool is_root = done.low == number[done.v];
      if (!call.empty()) {
        auto& parent = call.back();
        parent.low = std::min(parent.low, done.low);
        parent.leaves = parent.leaves || done.leaves || is_root;
      }
      if (!is_root) continue;
      complete(done.v, !done.leaves, [&](auto&& visit) {
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          visit(w);
        } while (w != done.v);
      });
    }
  }
}

}  // namespace

// Every state is reachable from state 0, so the states that reach it are its component. When
// that is all of them (a reversible net, the common case) the graph is one bottom component
// and the transitions live are those enabled somewhere. Otherwise state 0's component has an
// edge out and is not bottom, and the rest goes to one iterative Tarjan pass (no edge of the
// rest enters state 0's component: its source would reach state 0).
SccSummary analyse_components(const Net& net, const StateSpace& g, std::size_t max_home_kept,
                              unsigned max_sweeps) {
  if (!g.graph) throw std::logic_error("analyse_components needs a complete graph");
  if (g.states >= kInFirstBottom) throw std::length_error("too many states for the SCC pass");
  SccSummary s;
  const auto n = static_cast<std::uint32_t>(g.states);
  // 0: unvisited; 1..n: DFS number + 1 while on the stack; kDone / kInFirstBottom after.
  detail::PageBuffer number_memory(std::size_t{n} * sizeof(std::uint32_t));
  auto* number = reinterpret_cast<std::uint32_t*>(number_memory.data());
  const auto reach = states_reaching_state0(g, max_sweeps);
  bool one_component = false;
  std::uint64_t first_bottom_size = 0;
  if (reach) {
    for (const auto word : *reach) s.states_reaching_initial += std::popcount(word);
    // All of them: one bottom component (Tarjan below then finds nothing left to visit).
    one_component = s.states_reaching_initial == n;
    for (std::uint32_t v = 0; v < n; ++v) {
      if ((((*reach)[v >> 6] >> (v & 63)) & 1) != 0) {
        number[v] = one_component ? kInFirstBottom : kDone;
      }
    }
    s.component_count = 1;  // state 0's
    if (one_component) {
      s.bottom_component_count = 1;
      first_bottom_size = n;
    }
  }
  LiveTransitions live(net, g);
  tarjan(g, number, [&](std::uint32_t root, bool bottom, auto&& members) {
    ++s.component_count;
    const bool first_bottom = bottom && s.bottom_component_count++ == 0;
    if (bottom) live.begin_bottom();
    std::uint64_t size = 0;
    members([&](std::uint32_t w) {
      number[w] = first_bottom ? kInFirstBottom : kDone;
      ++size;
      if (bottom) live.visit(w);
    });
    if (bottom) live.end_bottom();
    if (first_bottom) first_bottom_size = size;
    if (root == 0) s.states_reaching_initial = size;
  });
  // One bottom component holding every state: live means enabled somewhere, as explored.
  s.transition_live = one_component ? g.transition_enabled : live.live();
  s.live = std::find(s.transition_live.begin(), s.transition_live.end(), false) ==
           s.transition_live.end();
  s.reversible = s.component_count == 1;
  if (s.bottom_component_count == 1) {
    s.home_marking_count = first_bottom_size;
    for (std::uint32_t v = 0; v < n && s.home_markings.size() < max_home_kept; ++v) {
      if (number[v] == kInFirstBottom) s.home_markings.push_back(v);
    }
  }
  return s;
}

std::vector<bool> states_reaching(const StateSpace& g, std::uint32_t target) {
  const auto n = static_cast<std::uint32_t>(g.states);
  // Reverse edges by counting sort.
  std::vector<std::uint64_t> rstart(n + 1, 0);
  for (auto w : g.edge_target) ++rstart[w + 1];
  for (std::uint32_t v = 0; v < n; ++v) rstart[v + 1] += rstart[v];
  std::vector<std::uint32_t> rsrc(g.edge_target.size());
  std::vector<std::uint64_t> fill(rstart.begin(), rstart.end() - 1);
  for (std::uint32_t v = 0; v < n; ++v) {
    for (auto e = g.edge_start[v]; e < g.edge_start[v + 1]; ++e) rsrc[fill[g.edge_target[e]]++] = v;
  }
  std::vector<bool> seen(n, false);
  std::vector<std::uint32_t> queue{target};
  seen[target] = true;
  while (!queue.empty()) {
    const auto v = queue.back();
    queue.pop_back();
    for (auto e = rstart[v]; e < rstart[v + 1]; ++e) {
      if (!seen[rsrc[e]]) {
        seen[rsrc[e]] = true;
        queue.push_back(rsrc[e]);
      }
    }
  }
  return seen;
}

}  // namespace pfnav::petri
