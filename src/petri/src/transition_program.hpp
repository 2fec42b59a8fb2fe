#pragma once
// Transitions compiled against a MarkingCodec: enabling tests and effects as word operations on
// a packed state, so the explorer never decodes a marking to expand it.

#include <cstdint>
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

struct CompiledTransition {
  std::vector<Guard> guards;
  std::vector<Update> updates;
  bool never_enabled = false;  // needs more than one token on a one-token (grouped) place
};

struct TransitionProgram {
  std::vector<CompiledTransition> transitions;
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
  std::vector<PlaceScan> ungrouped;

  TransitionProgram(const Net& net, const MarkingCodec& codec);
};

}  // namespace pfnav::petri::detail
