#include "pfnav/petri/state_store.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace pfnav::petri {

namespace {
constexpr unsigned kInitialBits = 10;
}  // namespace

StateStore::StateStore(std::size_t state_bytes)
    : bytes_(state_bytes),
      tail_mask_(state_bytes % 8 == 0 ? ~std::uint64_t{0}
                                      : (std::uint64_t{1} << (8 * (state_bytes % 8))) - 1) {
  // Blocks of 4 to 8 MiB: whole huge pages.
  block_shift_ = 12;
  while ((std::size_t{1} << block_shift_) * std::max<std::size_t>(bytes_, 1) <
         (std::size_t{4} << 20)) {
    ++block_shift_;
  }
  block_mask_ = (1u << block_shift_) - 1;
  allocate_slots(std::size_t{1} << kInitialBits);
}

std::size_t StateStore::memory_bytes() const {
  return size_ * bytes_ + slot_count_ * sizeof(std::uint32_t);
}

void StateStore::allocate_slots(std::size_t count) {
  slot_memory_ = detail::PageBuffer(count * sizeof(std::uint32_t));
  slots_ = reinterpret_cast<std::uint32_t*>(slot_memory_.data());
  slot_count_ = count;
  slot_mask_ = count - 1;
  index_bits_ = static_cast<unsigned>(std::countr_zero(count));
  index_mask_ = index_bits_ >= 32 ? 0xFFFFFFFFu : (1u << index_bits_) - 1;
}

std::optional<std::uint32_t> StateStore::find(const std::uint8_t* state) const {
  const std::uint64_t h = hash(state);
  const std::uint32_t tag = tag_of(h);
  for (std::uint64_t pos = h & slot_mask_;; pos = (pos + 1) & slot_mask_) {
    const std::uint32_t slot = slots_[pos];
    if (slot == 0) return std::nullopt;
    if (tag_matches(slot, tag)) {
      const std::uint32_t index = (slot & index_mask_) - 1;
      if (same(index, state)) return index;
    }
  }
}

void StateStore::add_block() {
  blocks_.emplace_back((std::size_t{1} << block_shift_) * bytes_ + 8);
}

bool StateStore::reserve_pending(std::size_t pending) {
  // Pending ids are indices to be: they must fit below the 2^32 - 2 states a slot can name.
  if (size_ + pending >= std::size_t{0xFFFFFFFEu})
    throw std::length_error("state store full (2^32 states)");
  // At most half full, as after a sequential insert; and room for every pending state, so that a
  // claim always finds an empty slot (the round's new states are usually far fewer than its
  // successors: the load passes a half only for a round, and the next one grows the table).
  std::size_t count = slot_count_;
  while (size_ * 2 > count || size_ + pending >= count) count *= 2;
  if (count == slot_count_) return false;
  allocate_slots(count);
  ++generation_;
  return true;
}

void StateStore::reserve_states(std::size_t count) {
  while (((size_ + count + block_mask_) >> block_shift_) > blocks_.size()) add_block();
}

void StateStore::grow() {
  allocate_slots(slot_count_ * 2);
  ++generation_;
  // Re-insert every state; hashes are computed 32 states ahead and their slots prefetched,
  // so the random writes overlap.
  constexpr std::uint32_t kAhead = 32;
  std::uint64_t ahead[kAhead];
  const auto n = static_cast<std::uint32_t>(size_);
  for (std::uint32_t i = 0; i < n + kAhead; ++i) {
    if (i >= kAhead) {
      const std::uint64_t h = ahead[i % kAhead];
      std::uint64_t pos = h & slot_mask_;
      while (slots_[pos] != 0) pos = (pos + 1) & slot_mask_;
      slots_[pos] = make_slot(tag_of(h), i - kAhead);
    }
    if (i < n) {
      ahead[i % kAhead] = hash((*this)[i]);
      prefetch_slot(ahead[i % kAhead]);
    }
  }
}

}  // namespace pfnav::petri
