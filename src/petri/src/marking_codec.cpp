#include "pfnav/petri/marking_codec.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace pfnav::petri {

namespace {
constexpr unsigned kMaxFieldBits = 32;

// The next offset at which a field of `width` bits fits without crossing a 64-bit word.
std::uint32_t place_field(std::uint32_t offset, unsigned width) {
  if ((offset & 63) + width > 64) offset = (offset | 63) + 1;
  return offset;
}

unsigned bits_for(std::uint64_t max_value) {
  return max_value == 0 ? 0u : static_cast<unsigned>(std::bit_width(max_value));
}
std::uint64_t mask_of(unsigned width) {
  return width == 0 ? 0 : (width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1);
}
}  // namespace

MarkingCodec::MarkingCodec(const Net& net, const std::vector<std::uint64_t>& bounds,
                           const std::vector<std::vector<std::uint32_t>>& one_hot_groups,
                           const std::vector<ImpliedPlace>& implied, unsigned default_bits)
    : implied_(implied) {
  fields_.resize(net.place_count());
  for (std::size_t i = 0; i < implied_.size(); ++i) {
    fields_[implied_[i].place].implied = static_cast<std::int32_t>(i);
  }
  std::uint32_t offset = 0;
  for (const auto& places : one_hot_groups) {
    Group g;
    g.places = places;
    const unsigned width = bits_for(places.size() - 1);
    offset = place_field(offset, width);
    g.offset = offset;
    g.mask = mask_of(width);
    offset += width;
    const auto gi = static_cast<std::int32_t>(groups_.size());
    for (std::uint32_t i = 0; i < places.size(); ++i) {
      fields_[places[i]].group = gi;
      fields_[places[i]].group_pos = i;
      fields_[places[i]].max = 1;
    }
    groups_.push_back(std::move(g));
  }
  for (std::size_t p = 0; p < fields_.size(); ++p) {
    auto& f = fields_[p];
    if (f.group >= 0 || f.implied >= 0) continue;
    const std::uint64_t b =
        p < bounds.size() ? bounds[p] : std::numeric_limits<std::uint64_t>::max();
    unsigned width = b == std::numeric_limits<std::uint64_t>::max()
                         ? std::max(default_bits, bits_for(net.initial_marking()[p]))
                         : bits_for(b);
    width = std::min(width, kMaxFieldBits);
    // A zero-width field (a place that is always empty) reads word 0 through a zero mask: it
    // must not point past the last word.
    offset = place_field(offset, width);
    f.offset = width == 0 ? 0 : offset;
    f.width = static_cast<std::uint8_t>(width);
    f.mask = mask_of(width);
    f.max = static_cast<Tokens>(f.mask);
    offset += width;
  }
  bits_ = offset;
  bytes_ = std::max<std::size_t>(1, (bits_ + 7) / 8);
}

void MarkingCodec::decode(const std::uint64_t* state, Tokens* marking) const {
  for (std::size_t p = 0; p < fields_.size(); ++p) {
    const auto& f = fields_[p];
    if (f.group < 0 && f.implied < 0)
      marking[p] = static_cast<Tokens>(load(state, f.offset, f.mask));
  }
  for (const auto& g : groups_) {
    for (auto p : g.places) marking[p] = 0;
    marking[g.places[load(state, g.offset, g.mask)]] = 1;
  }
  for (const auto& ip : implied_) marking[ip.place] = implied_value(state, ip);
}

bool MarkingCodec::encode(const Tokens* marking, std::uint64_t* state) const {
  std::fill(state, state + words(), std::uint64_t{0});
  for (std::size_t p = 0; p < fields_.size(); ++p) {
    const auto& f = fields_[p];
    if (f.group >= 0 || f.implied >= 0) continue;
    if (marking[p] > f.max) return false;
    store(state, f.offset, f.mask, marking[p]);
  }
  for (const auto& g : groups_) {
    int marked = -1;
    for (std::uint32_t i = 0; i < g.places.size(); ++i) {
      const Tokens v = marking[g.places[i]];
      if (v > 1 || (v == 1 && marked >= 0)) return false;
      if (v == 1) marked = static_cast<int>(i);
    }
    if (marked < 0) return false;
    store(state, g.offset, g.mask, static_cast<std::uint64_t>(marked));
  }
  return true;
}

std::vector<ImpliedPlace> implied_places(const Net& net,
                                         const std::vector<std::vector<std::int64_t>>& p_invariants,
                                         const std::vector<std::vector<std::uint32_t>>& groups,
                                         const std::vector<std::uint64_t>& bounds) {
  std::vector<bool> taken(net.place_count(), false);  // grouped, or in a chosen invariant
  for (const auto& g : groups) {
    for (auto p : g) taken[p] = true;
  }
  std::vector<ImpliedPlace> out;
  for (const auto& x : p_invariants) {
    bool usable = true;
    std::int64_t constant = 0;
    for (std::uint32_t p = 0; p < x.size() && usable; ++p) {
      if (x[p] == 0) continue;
      if (taken[p] || bounds[p] == std::numeric_limits<std::uint64_t>::max()) usable = false;
      constant += x[p] * static_cast<std::int64_t>(net.initial_marking()[p]);
    }
    if (!usable) continue;
    // Give up the place with the widest field.
    std::uint32_t best = 0;
    unsigned best_bits = 0;
    for (std::uint32_t p = 0; p < x.size(); ++p) {
      if (x[p] != 0 && bits_for(bounds[p]) > best_bits) {
        best = p;
        best_bits = bits_for(bounds[p]);
      }
    }
    // A one-bit place saves little and costs a computation in every guard that reads it.
    if (best_bits < 2) continue;
    ImpliedPlace ip{best, constant, x[best], {}};
    for (std::uint32_t p = 0; p < x.size(); ++p) {
      if (x[p] == 0) continue;
      taken[p] = true;
      if (p != best) ip.terms.push_back({p, x[p]});
    }
    out.push_back(std::move(ip));
  }
  return out;
}

std::vector<std::vector<std::uint32_t>> one_hot_groups(
    const Net& net, const std::vector<std::vector<std::int64_t>>& p_invariants) {
  std::vector<std::vector<std::uint32_t>> candidates;
  for (const auto& x : p_invariants) {
    std::vector<std::uint32_t> places;
    std::uint64_t initial = 0;
    bool binary = true;
    for (std::uint32_t p = 0; p < x.size(); ++p) {
      if (x[p] == 0) continue;
      if (x[p] != 1) binary = false;
      places.push_back(p);
      initial += net.initial_marking()[p];
    }
    if (binary && initial == 1 && places.size() >= 2) candidates.push_back(std::move(places));
  }
  // Saving of a group of n places: n bits become ceil(log2 n).
  const auto saving = [](const std::vector<std::uint32_t>& g) {
    return static_cast<long>(g.size()) - static_cast<long>(std::bit_width(g.size() - 1));
  };
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](const auto& a, const auto& b) { return saving(a) > saving(b); });
  std::vector<bool> used(net.place_count(), false);
  std::vector<std::vector<std::uint32_t>> chosen;
  for (auto& g : candidates) {
    if (std::any_of(g.begin(), g.end(), [&](std::uint32_t p) { return used[p]; })) continue;
    for (auto p : g) used[p] = true;
    chosen.push_back(std::move(g));
  }
  return chosen;
}

}  // namespace pfnav::petri
