#include "expander.hpp"

#include <algorithm>
#include <cstring>

namespace pfnav::petri::detail {

Expander::Expander(const Net& net, const MarkingCodec& codec, const TransitionProgram& program,
                   std::size_t max_deadlocks_kept, bool record_origins)
    : net_(net),
      codec_(codec),
      program_(program),
      max_deadlocks_kept_(max_deadlocks_kept),
      record_origins_(record_origins),
      current_(codec.words(), 0),
      implied_values_(program.implied.size(), 0) {
  tally.place_bound = net.initial_marking();
  tally.ever_enabled.assign(net.transition_count(), 0);
}

std::optional<Overflow> Expander::try_fire(std::uint32_t t) {
  const std::uint64_t* state = current_.data();
  const auto& r = program_.ranges[t];
  for (auto k = r.guard_begin; k < r.guard_end; ++k) {
    if (!program_.guards[k].holds(state)) return std::nullopt;
  }
  for (auto k = r.implied_begin; k < r.implied_end; ++k) {
    const auto& g = program_.implied_guards[k];
    if (implied_values_[g.implied] < g.weight) return std::nullopt;
  }
  ++enabled_;
  tally.ever_enabled[t] = 1;
  std::uint64_t* next = batch_->append(state);
  for (auto k = r.update_begin; k < r.update_end; ++k) {
    const auto& u = program_.updates[k];
    auto& word = next[u.field.word];
    switch (u.kind) {
      case Update::kAdd: {
        const std::uint64_t value = ((word >> u.field.shift) & u.field.mask) + u.amount;
        if (value > u.max) return Overflow{u.place, value};
        word += u.amount << u.field.shift;
        if (value > tally.place_bound[u.place])
          tally.place_bound[u.place] = static_cast<Tokens>(value);
        break;
      }
      case Update::kSubtract:
        word -= u.amount << u.field.shift;
        break;
      case Update::kMoveGroupToken:
        word = (word & ~(u.field.mask << u.field.shift)) | (u.amount << u.field.shift);
        tally.place_bound[u.place] = std::max<Tokens>(tally.place_bound[u.place], 1);
        break;
      case Update::kNone:
        break;
    }
  }
  batch_->hashes.push_back(store_->hash(reinterpret_cast<const std::uint8_t*>(next)));
  if (record_origins_) {
    batch_->parents.push_back(source_);
    batch_->transitions.push_back(t);
  }
  return std::nullopt;
}

std::optional<Overflow> Expander::try_triggered(std::uint32_t place) {
  for (auto k = program_.trigger_start[place]; k < program_.trigger_start[place + 1]; ++k) {
    if (auto o = try_fire(program_.trigger_transitions[k])) return o;
  }
  return std::nullopt;
}

std::optional<Overflow> Expander::expand(std::uint32_t v, const std::uint8_t* bytes,
                                         const StateStore& store, SuccessorBatch& batch) {
  source_ = v;
  enabled_ = 0;
  store_ = &store;
  batch_ = &batch;
  std::uint64_t* state = current_.data();
  current_.back() = 0;  // the stored bytes may end inside the last word
  std::memcpy(state, bytes, codec_.bytes());
  std::uint64_t tokens = program_.groups.size();
  // Every implied value first: a transition an implied place triggers may be guarded by
  // another implied place, whose value must be this state's, not the last one's.
  for (std::size_t i = 0; i < program_.implied.size(); ++i) {
    const auto& ip = program_.implied[i];
    const auto value = ip.value(state);
    implied_values_[i] = value;
    tokens += value;
    if (value > tally.place_bound[ip.place])
      tally.place_bound[ip.place] = static_cast<Tokens>(value);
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
  tally.max_tokens_in_marking = std::max(tally.max_tokens_in_marking, tokens);
  tally.firings += enabled_;
  if (enabled_ == 0) {
    if (tally.deadlocks.size() < max_deadlocks_kept_) {
      Marking m(net_.place_count());
      codec_.decode(state, m.data());
      tally.deadlocks.emplace_back(v, std::move(m));
    }
    ++tally.deadlock_count;
  }
  return std::nullopt;
}

}  // namespace pfnav::petri::detail
