#pragma once
// The packed layout of a stored marking. Each place gets a bit field just wide enough for its
// bound; a set of places that a 0/1 P-invariant keeps at exactly one token (a state-machine
// component, e.g. the control flow of one process) shares a single field holding the index of
// the marked place. No field crosses a 64-bit word, so a field is read and written with one
// aligned word operation on a word buffer (no store-forwarding stalls when a successor is
// edited right after it was copied); stored, a state is the first bytes() bytes of its words.
// A place that a P-invariant determines from places that are stored (an implied place) is not
// stored at all: its value is (c - Σ coef·m(p)) / divisor, computed when a guard needs it.

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "pfnav/petri/net.hpp"

namespace pfnav::petri {

// m(place) = (constant - Σ coef·m(term)) / divisor, from a P-invariant x with x·m = constant.
struct ImpliedPlace {
  std::uint32_t place;
  std::int64_t constant;
  std::int64_t divisor;
  std::vector<std::pair<std::uint32_t, std::int64_t>> terms;  // stored places only
};

class MarkingCodec {
 public:
  // `bounds[p]` is the largest value place p must hold (UINT64_MAX: unknown, given
  // `default_bits`); `one_hot_groups` are disjoint place sets with exactly one token.
  MarkingCodec(const Net& net, const std::vector<std::uint64_t>& bounds,
               const std::vector<std::vector<std::uint32_t>>& one_hot_groups,
               const std::vector<ImpliedPlace>& implied = {}, unsigned default_bits = 8);

  std::size_t bytes() const { return bytes_; }
  std::size_t words() const { return (bytes_ + 7) / 8; }
  std::size_t bits() const { return bits_; }
  std::size_t group_count() const { return groups_.size(); }
  std::size_t place_count() const { return fields_.size(); }
  // Largest value an ungrouped place can hold in its field.
  Tokens capacity(std::size_t p) const { return fields_[p].max; }
  bool grouped(std::size_t p) const { return fields_[p].group >= 0; }
  bool implied(std::size_t p) const { return fields_[p].implied >= 0; }
  const std::vector<ImpliedPlace>& implied_places() const { return implied_; }
  unsigned width(std::size_t p) const { return fields_[p].width; }

  // Where place p lives: the bit field to read, and for a grouped place the field value that
  // means "p holds the group's token" (the field is then the group's).
  struct Location {
    std::uint32_t offset;
    std::uint64_t mask;
    bool grouped;
    std::uint32_t value_if_marked;
  };
  Location location(std::size_t p) const {
    const auto& f = fields_[p];
    if (f.group < 0) return {f.offset, f.mask, false, 0};
    const auto& g = groups_[static_cast<std::size_t>(f.group)];
    return {g.offset, g.mask, true, f.group_pos};
  }
  const std::vector<std::uint32_t>& group_places(std::size_t g) const { return groups_[g].places; }

  // Word buffers hold words() words; bits past bits() are zero.
  void decode(const std::uint64_t* state, Tokens* marking) const;
  // False when a value does not fit its field or a group is not exactly one-hot.
  bool encode(const Tokens* marking, std::uint64_t* state) const;

  Tokens get(const std::uint64_t* state, std::size_t p) const {
    const auto& f = fields_[p];
    if (f.implied >= 0) return implied_value(state, implied_[static_cast<std::size_t>(f.implied)]);
    if (f.group < 0) return static_cast<Tokens>(load(state, f.offset, f.mask));
    const auto& g = groups_[static_cast<std::size_t>(f.group)];
    return load(state, g.offset, g.mask) == f.group_pos ? 1 : 0;
  }
  // Writes the new value of place p after a firing. For a grouped place only the value 1 is
  // written (it moves the group's token here); 0 is implied by the other place getting 1.
  // Returns false when v does not fit.
  bool set_after_firing(std::uint64_t* state, std::size_t p, std::uint64_t v) const {
    const auto& f = fields_[p];
    if (f.group < 0) {
      if (v > f.max) return false;
      store(state, f.offset, f.mask, v);
      return true;
    }
    if (v > 1) return false;
    if (v == 1) {
      const auto& g = groups_[static_cast<std::size_t>(f.group)];
      store(state, g.offset, g.mask, f.group_pos);
    }
    return true;
  }

 private:
  struct Field {
    std::uint32_t offset = 0;  // bit offset
    std::uint8_t width = 0;
    std::uint64_t mask = 0;
    Tokens max = 0;
    std::int32_t group = -1;
    std::uint32_t group_pos = 0;
    std::int32_t implied = -1;
  };
  Tokens implied_value(const std::uint64_t* state, const ImpliedPlace& ip) const {
    std::int64_t v = ip.constant;
    for (const auto& [q, coef] : ip.terms) {
      v -= coef * static_cast<std::int64_t>(load(state, fields_[q].offset, fields_[q].mask));
    }
    return static_cast<Tokens>(v / ip.divisor);
  }
  struct Group {
    std::uint32_t offset = 0;
    std::uint64_t mask = 0;
    std::vector<std::uint32_t> places;
  };

  static std::uint64_t load(const std::uint64_t* s, std::uint32_t offset, std::uint64_t mask) {
    return (s[offset >> 6] >> (offset & 63)) & mask;
  }
  static void store(std::uint64_t* s, std::uint32_t offset, std::uint64_t mask, std::uint64_t v) {
    const unsigned shift = offset & 63;
    auto& w = s[offset >> 6];
    w = (w & ~(mask << shift)) | (v << shift);
  }

  std::vector<Field> fields_;
  std::vector<Group> groups_;
  std::vector<ImpliedPlace> implied_;
  std::size_t bits_ = 0;
  std::size_t bytes_ = 0;
};

// Implied places from P-invariants: each chosen invariant has only ungrouped places, shares
// none with another chosen one, and gives up one place (the widest field) to be computed.
std::vector<ImpliedPlace> implied_places(const Net& net,
                                         const std::vector<std::vector<std::int64_t>>& p_invariants,
                                         const std::vector<std::vector<std::uint32_t>>& groups,
                                         const std::vector<std::uint64_t>& bounds);

// One-hot groups from P-invariants: invariants with 0/1 coefficients whose initial weighted sum
// is 1, chosen greedily (largest saving first) so that no place is in two groups.
std::vector<std::vector<std::uint32_t>> one_hot_groups(
    const Net& net, const std::vector<std::vector<std::int64_t>>& p_invariants);

}  // namespace pfnav::petri
