#include "pfnav/petri/coverability.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>

namespace pfnav::petri {

namespace {

struct Node {
  Marking m;
  std::int64_t parent;
};

struct MarkingHash {
  std::size_t operator()(const Marking& m) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (auto v : m) h = (h ^ v) * 0xD6E8FEB86659FD93ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};

bool covers(const Marking& big, const Marking& small) {
  for (std::size_t p = 0; p < big.size(); ++p) {
    if (big[p] != kOmega && (small[p] == kOmega || big[p] < small[p])) return false;
  }
  return true;
}

bool enabled_omega(const Net& net, const Marking& m, std::size_t t) {
  for (const auto& a : net.pre(t)) {
    if (m[a.place] != kOmega && m[a.place] < a.weight) return false;
  }
  return true;
}

}  // namespace

CoverabilityResult coverability(const Net& net, std::uint64_t max_nodes) {
  const std::size_t P = net.place_count();
  CoverabilityResult r;
  r.unbounded_place.assign(P, false);
  r.place_bound.assign(P, 0);
  r.transition_enabled.assign(net.transition_count(), false);
  std::vector<Node> nodes{{net.initial_marking(), -1}};
  std::unordered_map<Marking, std::int64_t, MarkingHash> seen{{net.initial_marking(), 0}};
  // Breadth-first, so that the ancestor chains walked for acceleration stay short.
  std::deque<std::int64_t> work{0};
  while (!work.empty()) {
    const auto i = work.front();
    work.pop_front();
    const Marking m = nodes[static_cast<std::size_t>(i)].m;
    for (std::size_t t = 0; t < net.transition_count(); ++t) {
      if (!enabled_omega(net, m, t)) continue;
      r.transition_enabled[t] = true;
      Marking next = m;
      for (const auto& e : net.effect(t)) {
        if (next[e.place] == kOmega) continue;
        const std::int64_t v = std::int64_t{next[e.place]} + e.delta;
        next[e.place] = v >= kOmega ? kOmega : static_cast<Tokens>(v);
      }
      // Acceleration: an ancestor strictly covered by `next` repeats with a gain.
      for (std::int64_t a = i; a >= 0; a = nodes[static_cast<std::size_t>(a)].parent) {
        const Marking& am = nodes[static_cast<std::size_t>(a)].m;
        if (am != next && covers(next, am)) {
          for (std::size_t p = 0; p < P; ++p) {
            if (next[p] != kOmega && next[p] > am[p]) next[p] = kOmega;
          }
        }
      }
      if (seen.count(next)) continue;
      if (nodes.size() >= max_nodes) {
        r.complete = false;
        r.incomplete_reason = "node limit " + std::to_string(max_nodes) + " reached";
        r.nodes = nodes.size();
        return r;
      }
      seen.emplace(next, static_cast<std::int64_t>(nodes.size()));
      nodes.push_back({next, i});
      work.push_back(static_cast<std::int64_t>(nodes.size() - 1));
    }
  }
  r.nodes = nodes.size();
  for (const auto& n : nodes) {
    for (std::size_t p = 0; p < P; ++p) {
      if (n.m[p] == kOmega) {
        r.unbounded_place[p] = true;
        r.bounded = false;
      } else {
        r.place_bound[p] = std::max(r.place_bound[p], n.m[p]);
      }
    }
  }
  return r;
}

}  // namespace pfnav::petri
