#include "transition_program.hpp"

#include <algorithm>

namespace pfnav::petri::detail {

namespace {
FieldRef field_of(const MarkingCodec::Location& loc) {
  return {loc.offset >> 6, loc.offset & 63, loc.mask};
}
}  // namespace

TransitionProgram::TransitionProgram(const Net& net, const MarkingCodec& codec) {
  const std::size_t P = net.place_count();
  std::vector<std::vector<std::uint32_t>> by_place(P);
  std::vector<std::int64_t> implied_index(P, -1);
  for (const auto& ip : codec.implied_places()) {
    implied_index[ip.place] = static_cast<std::int64_t>(implied.size());
    ImpliedScan scan{ip.place, ip.constant, ip.divisor, {}};
    for (const auto& [q, coef] : ip.terms)
      scan.terms.push_back({field_of(codec.location(q)), coef});
    implied.push_back(std::move(scan));
  }
  std::vector<CompiledTransition> transitions(net.transition_count());
  for (std::uint32_t t = 0; t < net.transition_count(); ++t) {
    auto& ct = transitions[t];
    for (const auto& a : net.pre(t)) {
      if (implied_index[a.place] >= 0) {
        ct.implied_guards.push_back({static_cast<std::uint32_t>(implied_index[a.place]), a.weight});
        continue;
      }
      const auto loc = codec.location(a.place);
      if (loc.grouped) {
        if (a.weight > 1) ct.never_enabled = true;
        ct.guards.push_back({field_of(loc), loc.value_if_marked, true});
      } else {
        ct.guards.push_back({field_of(loc), a.weight, false});
      }
    }
    for (const auto& e : net.effect(t)) {
      if (implied_index[e.place] >= 0) continue;  // follows from the stored places
      const auto loc = codec.location(e.place);
      Update u{Update::kNone, field_of(loc), 0, loc.mask, e.place};
      if (loc.grouped) {
        // +1 moves the group's token here; -1 is implied by the +1 elsewhere in the group.
        if (e.delta > 0)
          u = {Update::kMoveGroupToken, field_of(loc), loc.value_if_marked, 1, e.place};
        if (e.delta > 1)
          u = {Update::kAdd, field_of(loc), static_cast<std::uint64_t>(e.delta), 1, e.place};
      } else if (e.delta > 0) {
        u = {Update::kAdd, field_of(loc), static_cast<std::uint64_t>(e.delta), loc.mask, e.place};
      } else {
        u = {Update::kSubtract, field_of(loc), static_cast<std::uint64_t>(-e.delta), loc.mask,
             e.place};
      }
      if (u.kind != Update::kNone) ct.updates.push_back(u);
    }
    if (ct.never_enabled) continue;
    const auto pre = net.pre(t);
    if (pre.empty()) {
      source_transitions.push_back(t);
      continue;
    }
    // Trigger on a grouped place when there is one (it is marked in few states), else on a
    // stored place (read directly), else on an implied one.
    auto trigger = pre.front().place;
    int rank = 3;
    for (const auto& a : pre) {
      const int r = codec.grouped(a.place) ? 0 : (codec.implied(a.place) ? 2 : 1);
      if (r < rank) {
        rank = r;
        trigger = a.place;
      }
    }
    by_place[trigger].push_back(t);
  }
  flatten(transitions);
  trigger_start.assign(1, 0);
  for (auto& ts : by_place) {
    trigger_transitions.insert(trigger_transitions.end(), ts.begin(), ts.end());
    trigger_start.push_back(static_cast<std::uint32_t>(trigger_transitions.size()));
  }
  for (std::size_t g = 0; g < codec.group_count(); ++g) {
    const auto& places = codec.group_places(g);
    groups.push_back({field_of(codec.location(places.front())), places});
  }
  for (std::uint32_t p = 0; p < P; ++p) {
    if (!codec.grouped(p) && !codec.implied(p))
      ungrouped.push_back({field_of(codec.location(p)), p});
  }
}

void TransitionProgram::flatten(const std::vector<CompiledTransition>& transitions) {
  const auto size = [](const auto& v) { return static_cast<std::uint32_t>(v.size()); };
  for (const auto& ct : transitions) {
    Range r{};
    r.guard_begin = size(guards);
    guards.insert(guards.end(), ct.guards.begin(), ct.guards.end());
    r.guard_end = size(guards);
    r.implied_begin = size(implied_guards);
    implied_guards.insert(implied_guards.end(), ct.implied_guards.begin(), ct.implied_guards.end());
    r.implied_end = size(implied_guards);
    r.update_begin = size(updates);
    updates.insert(updates.end(), ct.updates.begin(), ct.updates.end());
    r.update_end = size(updates);
    ranges.push_back(r);
  }
}

}  // namespace pfnav::petri::detail
