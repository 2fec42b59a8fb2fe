#pragma once
// Transitions compiled against a MarkingCodec: enabling tests and effects as word operations on
// a packed state, so the explorer never decodes a marking to expand it.

#include <cstdint>
#include <span>
#include <vector>

#include "pfnav/petri/marking_codec.hpp"
#include "pfnav/petri/net.hpp"

namespace pfnav::petri::detail {

// One bit field of a packed state.
struct FieldRef {
  std::uint32_t word;
  std::uint32_t shift;
  std::uint64_t mask;
  std::uint64_t read(const std::uint64_t* s) const { return (s[word] >> shift) & mask; }
};

// "place holds >= weight tokens": field >= value, or for a grouped place field == value.
struct Guard {
  FieldRef field;
  std::uint64_t value;
  bool equal;
  bool holds(const std::uint64_t* s) const {
    const auto v = field.read(s);
    return equal ? v == value : v >= value;
  }
};

// The change firing makes to one place.
struct Update {
  enum Kind : std::uint8_t { kAdd, kSubtract, kMoveGroupToken, kNone };
  Kind kind;
  FieldRef field;
  std::uint64_t amount;  // tokens added/removed, or the group value to set
  std::uint64_t max;     // field capacity (kAdd)
  std::uint32_t place;
};

// "implied place holds >= weight tokens", checked on the values computed for the state.
struct ImpliedGuard {
  std::uint32_t implied;  // index into TransitionProgram::implied
  std::uint64_t weight;
};

struct CompiledTransition {
  std::vector<Guard> guards;
  std::vector<ImpliedGuard> implied_guards;
  std::vector<Update> updates;
  bool never_enabled = false;  // needs more than one token on a one-token (grouped) place
};

struct TransitionProgram {
  // Guards, implied guards and updates of all transitions in three flat arrays (one cache-
  // friendly sweep per state); `ranges[t]` delimits transition t's parts.
  struct Range {
    std::uint32_t guard_begin, guard_end, implied_begin, implied_end, update_begin, update_end;
  };
  std::vector<Range> ranges;
  std::vector<Guard> guards;
  std::vector<ImpliedGuard> implied_guards;
  std::vector<Update> updates;
  // Candidates: each transition is tried only when its trigger place is marked.
  std::vector<std::uint32_t> trigger_start;  // per place, into trigger_transitions
  std::vector<std::uint32_t> trigger_transitions;
  std::vector<std::uint32_t> source_transitions;  // no input place: always candidates
  // Fields to scan per state: one per group, one per ungrouped place.
  struct GroupScan {
    FieldRef field;
    std::vector<std::uint32_t> places;  // by field value
  };
  std::vector<GroupScan> groups;
  struct PlaceScan {
    FieldRef field;
    std::uint32_t place;
  };
  std::vector<PlaceScan> ungrouped;  // stored ones
  struct ImpliedScan {
    std::uint32_t place;
    std::int64_t constant, divisor;
    std::vector<std::pair<FieldRef, std::int64_t>> terms;
    std::uint64_t value(const std::uint64_t* s) const {
      std::int64_t v = constant;
      for (const auto& [f, coef] : terms) v -= coef * static_cast<std::int64_t>(f.read(s));
      return static_cast<std::uint64_t>(v / divisor);
    }
  };
  std::vector<ImpliedScan> implied;

  TransitionProgram(const Net& net, const MarkingCodec& codec);

 private:
  void flatten(const std::vector<CompiledTransition>& transitions);
};

}  // namespace pfnav::petri::detail
