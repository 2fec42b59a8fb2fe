#include "pfnav/petri/liveness.hpp"

#include <stdexcept>

#include "pfnav/petri/firing.hpp"

namespace pfnav::petri {

namespace {

constexpr std::uint32_t kUnvisited = 0xFFFFFFFFu;

// Iterative Tarjan; returns the component of each state (components numbered in the order
// Tarjan completes them, i.e. reverse topological order).
std::vector<std::uint32_t> tarjan(const StateSpace& g, std::uint64_t& count) {
  const auto n = static_cast<std::uint32_t>(g.states);
  std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0), comp(n, kUnvisited);
  std::vector<std::uint32_t> stack;
  struct Frame {
    std::uint32_t v;
    std::uint64_t edge;
  };
  std::vector<Frame> call;
  std::uint32_t next_index = 0;
  count = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    call.push_back({root, g.edge_start[root]});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    while (!call.empty()) {
      auto& f = call.back();
      if (f.edge < g.edge_start[f.v + 1]) {
        const std::uint32_t w = g.edge_target[f.edge++];
        if (index[w] == kUnvisited) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          call.push_back({w, g.edge_start[w]});
        } else if (comp[w] == kUnvisited) {
          low[f.v] = std::min(low[f.v], index[w]);
        }
        continue;
      }
      const std::uint32_t v = f.v;
      call.pop_back();
      if (!call.empty()) low[call.back().v] = std::min(low[call.back().v], low[v]);
      if (low[v] == index[v]) {
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          comp[w] = static_cast<std::uint32_t>(count);
        } while (w != v);
        ++count;
      }
    }
  }
  return comp;
}

}  // namespace

SccSummary analyse_components(const Net& net, const StateSpace& g, std::size_t max_home_kept) {
  if (!g.graph) throw std::logic_error("analyse_components needs a complete graph");
  SccSummary s;
  const auto comp = tarjan(g, s.component_count);
  std::vector<bool> bottom(s.component_count, true);
  for (std::uint32_t v = 0; v < g.states; ++v) {
    for (auto e = g.edge_start[v]; e < g.edge_start[v + 1]; ++e) {
      if (comp[g.edge_target[e]] != comp[v]) bottom[comp[v]] = false;
    }
  }
  // Per bottom SCC, the transitions enabled somewhere in it.
  std::vector<std::int64_t> bottom_id(s.component_count, -1);
  for (std::uint64_t c = 0; c < s.component_count; ++c) {
    if (bottom[c]) bottom_id[c] = static_cast<std::int64_t>(s.bottom_component_count++);
  }
  const std::size_t T = net.transition_count();
  std::vector<std::vector<bool>> enabled_in(s.bottom_component_count, std::vector<bool>(T, false));
  std::uint32_t single_bottom = kUnvisited;
  for (std::uint32_t v = 0; v < g.states; ++v) {
    const auto b = bottom_id[comp[v]];
    if (b < 0) continue;
    single_bottom = comp[v];
    const Marking m = g.marking(v);
    for (std::size_t t = 0; t < T; ++t) {
      if (!enabled_in[static_cast<std::size_t>(b)][t] && is_enabled(net, m, t)) {
        enabled_in[static_cast<std::size_t>(b)][t] = true;
      }
    }
  }
  s.transition_live.assign(T, true);
  for (const auto& e : enabled_in) {
    for (std::size_t t = 0; t < T; ++t) s.transition_live[t] = s.transition_live[t] && e[t];
  }
  s.live = true;
  for (std::size_t t = 0; t < T; ++t) s.live = s.live && s.transition_live[t];
  s.reversible = s.component_count == 1;
  if (s.bottom_component_count == 1) {
    for (std::uint32_t v = 0; v < g.states; ++v) {
      if (comp[v] != single_bottom) continue;
      ++s.home_marking_count;
      if (s.home_markings.size() < max_home_kept) s.home_markings.push_back(v);
    }
  }
  const auto reach0 = states_reaching(g, 0);
  for (bool r : reach0) s.states_reaching_initial += r;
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
