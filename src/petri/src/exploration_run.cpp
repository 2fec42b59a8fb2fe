#include "exploration_run.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace pfnav::petri::detail {

ExplorationRun::ExplorationRun(const Net& net_, const MarkingCodec& codec_,
                               const ExplorationLimits& limits_, StateSpace& out_,
                               ExplorationVisitor* visitor_)
    : net(net_),
      codec(codec_),
      limits(limits_),
      out(out_),
      visitor(visitor_),
      start_time_(std::chrono::steady_clock::now()) {}

std::optional<Overflow> ExplorationRun::start(bool& go_on) {
  go_on = true;
  const std::size_t P = net.place_count();
  out.store = std::make_unique<StateStore>(codec.bytes());
  std::vector<std::uint64_t> packed(codec.words(), 0);
  if (!codec.encode(net.initial_marking().data(), packed.data())) {
    for (std::uint32_t p = 0; p < P; ++p) {
      if (!codec.grouped(p) && !codec.implied(p) && net.initial_marking()[p] > codec.capacity(p)) {
        return Overflow{p, net.initial_marking()[p]};
      }
    }
    // Groups and implied places come from invariants that m0 satisfies by construction.
    throw std::logic_error("the initial marking does not fit the layout its invariants gave");
  }
  out.store->insert(reinterpret_cast<const std::uint8_t*>(packed.data()));
  if (limits.build_graph) out.edge_start.push_back(0);
  if (visitor) {
    visitor->restart();
    marking.assign(P, 0);
    if (!visitor->discovered(0, 0, ExplorationVisitor::kNoTransition,
                             net.initial_marking().data())) {
      stop_by_visitor();
      go_on = false;
    }
  }
  return std::nullopt;
}

bool ExplorationRun::over_limits() {
  const auto& store = *out.store;
  if (store.size() > limits.max_states) {
    stop("state limit " + std::to_string(limits.max_states) + " reached");
    return true;
  }
  if (store.memory_bytes() + out.graph_bytes() > limits.max_memory_bytes) {
    stop("memory limit " + std::to_string(limits.max_memory_bytes >> 20) + " MiB reached");
    return true;
  }
  if (limits.max_seconds > 0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count() >
          limits.max_seconds) {
    char text[64];
    std::snprintf(text, sizeof text, "time limit %g s reached", limits.max_seconds);
    stop(text);
    return true;
  }
  return false;
}

void ExplorationRun::stop_by_visitor() {
  out.stopped_by_visitor = true;
  stop("stopped by the search");
}

void ExplorationRun::stop(std::string reason) {
  out.complete = false;
  out.incomplete_reason = std::move(reason);
}

void ExplorationRun::finish(std::span<const ExpansionTally* const> tallies) {
  out.states = out.store ? out.store->size() : 0;
  out.place_bound = net.initial_marking();
  out.transition_enabled.assign(net.transition_count(), false);
  std::vector<std::pair<std::uint32_t, Marking>> deadlocks;
  for (const auto* t : tallies) {
    for (std::size_t p = 0; p < out.place_bound.size(); ++p)
      out.place_bound[p] = std::max(out.place_bound[p], t->place_bound[p]);
    for (std::size_t k = 0; k < t->ever_enabled.size(); ++k)
      if (t->ever_enabled[k]) out.transition_enabled[k] = true;
    out.firings += t->firings;
    out.max_tokens_in_marking = std::max(out.max_tokens_in_marking, t->max_tokens_in_marking);
    out.deadlock_count += t->deadlock_count;
    deadlocks.insert(deadlocks.end(), t->deadlocks.begin(), t->deadlocks.end());
  }
  // Each tally kept its first few in state order: the first few of all are among them.
  std::stable_sort(deadlocks.begin(), deadlocks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (deadlocks.size() > limits.max_deadlocks_kept) deadlocks.resize(limits.max_deadlocks_kept);
  for (auto& d : deadlocks) out.deadlocks.push_back(std::move(d.second));
}

}  // namespace pfnav::petri::detail
