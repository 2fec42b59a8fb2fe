#pragma once
// A compact set of fixed-size byte strings (packed markings) with dense indices.
//
// Layout, and why: states live back to back in blocks of 4–8 MiB (no per-state header, no
// pointer, no vector doubling), so a state costs exactly its packed size there. The
// index is an open-addressing table of 32-bit slots with linear probing; a slot holds the
// state's index + 1 in its low bits and, in the bits the index does not need, a tag taken from
// the hash, so that almost every probe that would miss is rejected without touching the state
// bytes. The table grows at half load. Insertion order is breadth-first order: the store is its
// own BFS queue.

#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "pfnav/petri/page_buffer.hpp"

namespace pfnav::petri {

class StateStore {
 public:
  explicit StateStore(std::size_t state_bytes);

  // Inserts the state (state_bytes() bytes, readable +8 bytes), returns its index and whether
  // it was new.
  std::pair<std::uint32_t, bool> insert(const std::uint8_t* state) {
    return insert_hashed(state, hash(state));
  }
  // Memory-level parallelism for a batch of lookups: first touch the home slots of all, then
  // the state bytes of each one's first tag match, then insert them in order.
  void prefetch_slot(std::uint64_t h) const { __builtin_prefetch(&slots_[h & slot_mask_]); }
  // A probe made ahead of its insertion: the slots before `pos` hold other states (their tags
  // differ), and full slots never change until the table grows, so the insertion may resume
  // at `pos` while `generation` is current.
  struct Probe {
    std::uint64_t pos;
    std::uint32_t generation;
  };
  Probe probe_ahead(std::uint64_t h) const {
    const std::uint32_t tag = tag_of(h);
    std::uint64_t pos = h & slot_mask_;
    for (;; pos = (pos + 1) & slot_mask_) {
      const std::uint32_t slot = slots_[pos];
      if (slot == 0) break;
      if (tag_matches(slot, tag)) {
        __builtin_prefetch((*this)[(slot & index_mask_) - 1]);
        break;
      }
    }
    return {pos, generation_};
  }
  std::pair<std::uint32_t, bool> insert_hashed(const std::uint8_t* state, std::uint64_t h) {
    return insert_from(state, h, {h & slot_mask_, generation_});
  }
  std::pair<std::uint32_t, bool> insert_from(const std::uint8_t* state, std::uint64_t h,
                                             Probe probe) {
    const std::uint32_t tag = tag_of(h);
    std::uint64_t pos = probe.generation == generation_ ? probe.pos : h & slot_mask_;
    for (;; pos = (pos + 1) & slot_mask_) {
      const std::uint32_t slot = slots_[pos];
      if (slot == 0) break;
      if (tag_matches(slot, tag)) {
        const std::uint32_t index = (slot & index_mask_) - 1;
        if (same(index, state)) return {index, false};
      }
    }
    if (size_ >= std::size_t{0xFFFFFFFEu})
      throw std::length_error("state store full (2^32 states)");
    const auto index = static_cast<std::uint32_t>(size_);
    if ((index >> block_shift_) == blocks_.size()) add_block();
    std::memcpy(const_cast<std::uint8_t*>((*this)[index]), state, bytes_);
    ++size_;
    slots_[pos] = make_slot(tag, index);
    if (size_ * 2 > slot_count_) grow();
    return {index, true};
  }
  std::optional<std::uint32_t> find(const std::uint8_t* state) const;

  // Rounds of insertion from several threads (the parallel explorer). A round has three steps:
  // 1. `reserve_pending(n)` (one thread): room in the table for n more states; true when the
  //    table was replaced by a larger empty one, which `rehash(begin, end)` (any threads, each
  //    its share of [0, size())) fills before any claim.
  // 2. `claim` (any threads at once): looks the state up; if it is new, a slot is claimed for it
  //    with a *pending* id (size() + its position among the round's n candidates), and the
  //    state stays in the caller's memory, which `pending_state(id)` finds for the others.
  // 3. `reserve_states(k)` (one thread), then `commit` (any threads, distinct states) gives each
  //    of the k new states its index and its bytes, and `end_round(k)` (one thread) adds them.
  bool reserve_pending(std::size_t pending);
  void rehash(std::uint32_t begin, std::uint32_t end) {
    // As grow() does: hashes computed 32 states ahead and their slots prefetched (for writing),
    // so the random writes overlap.
    constexpr std::uint64_t kAhead = 32;
    std::uint64_t ahead[kAhead] = {};
    for (std::uint64_t i = begin; i < std::uint64_t{end} + kAhead; ++i) {
      if (i >= begin + kAhead) {
        const auto at = static_cast<std::uint32_t>(i - kAhead);
        const std::uint64_t h = ahead[at % kAhead];
        for (std::uint64_t pos = h & slot_mask_;; pos = (pos + 1) & slot_mask_) {
          std::uint32_t empty = 0;
          if (std::atomic_ref<std::uint32_t>(slots_[pos])
                  .compare_exchange_strong(empty, make_slot(tag_of(h), at),
                                           std::memory_order_relaxed)) {
            break;
          }
        }
      }
      if (i < end) {
        ahead[i % kAhead] = hash((*this)[static_cast<std::uint32_t>(i)]);
        __builtin_prefetch(&slots_[ahead[i % kAhead] & slot_mask_], 1);
      }
    }
  }
  template <typename PendingState>
  std::uint32_t claim(const std::uint8_t* state, std::uint64_t h, std::uint32_t pending,
                      PendingState&& pending_state, std::uint64_t& claimed_at) {
    const std::uint32_t tag = tag_of(h);
    for (std::uint64_t pos = h & slot_mask_;; pos = (pos + 1) & slot_mask_) {
      std::atomic_ref<std::uint32_t> cell(slots_[pos]);
      std::uint32_t slot = cell.load(std::memory_order_acquire);
      if (slot == 0) {
        // The pending state's bytes are written before the claim is published (release).
        if (cell.compare_exchange_strong(slot, make_slot(tag, pending), std::memory_order_acq_rel,
                                         std::memory_order_acquire)) {
          claimed_at = pos;
          return pending;
        }
      }
      if (tag_matches(slot, tag)) {
        const std::uint32_t index = (slot & index_mask_) - 1;
        const std::uint8_t* other = index < size_ ? (*this)[index] : pending_state(index);
        if (same_bytes(other, state)) return index;
      }
    }
  }
  void reserve_states(std::size_t count);
  void commit(std::uint32_t index, const std::uint8_t* state, std::uint64_t claimed_at) {
    std::memcpy(const_cast<std::uint8_t*>((*this)[index]), state, bytes_);
    slots_[claimed_at] = make_slot(tag_bits(slots_[claimed_at]), index);
  }
  void end_round(std::size_t count) { size_ += count; }
  // After the last round: the table at most half full, as the sequential inserts leave it.
  void end_rounds() {
    if (size_ * 2 > slot_count_) grow();
  }
  const std::uint8_t* operator[](std::uint32_t i) const {
    return blocks_[i >> block_shift_].data() + std::size_t{i & block_mask_} * bytes_;
  }
  std::size_t size() const { return size_; }
  std::size_t slot_count() const { return slot_count_; }
  std::size_t state_bytes() const { return bytes_; }
  // Bytes held by states and the index table together (the pages touched; the unused tail of
  // the last block is reserved address space only).
  std::size_t memory_bytes() const;

  // A multiply-fold hash over 8-byte words (wyhash's "mum": the two halves of a 128-bit
  // product xor-ed), one multiplication per 16 bytes; the state has 8 readable bytes past its
  // end, which are masked off.
  std::uint64_t hash(const std::uint8_t* s) const {
    constexpr std::uint64_t kK0 = 0xA0761D6478BD642Full, kK1 = 0xE7037ED1A0B428DBull;
    std::uint64_t h = 0x243F6A8885A308D3ull ^ bytes_;
    for (std::size_t i = 0; i < bytes_; i += 16) {
      std::uint64_t a, b = 0;
      std::memcpy(&a, s + i, 8);
      if (i + 8 > bytes_) a &= tail_mask_;
      if (i + 8 < bytes_) {
        std::memcpy(&b, s + i + 8, 8);
        if (i + 16 > bytes_) b &= tail_mask_;
      }
      h = mum(a ^ kK0 ^ h, b ^ kK1);
    }
    return mum(h ^ kK0, bytes_ ^ kK1);
  }

 private:
  static std::uint64_t mum(std::uint64_t a, std::uint64_t b) {
    __extension__ using Wide = unsigned __int128;
    const Wide r = static_cast<Wide>(a) * b;
    return static_cast<std::uint64_t>(r) ^ static_cast<std::uint64_t>(r >> 64);
  }
  void grow();
  void add_block();
  void allocate_slots(std::size_t count);
  std::uint32_t tag_of(std::uint64_t h) const {
    return index_bits_ >= 32 ? 0 : static_cast<std::uint32_t>(h >> 32) >> index_bits_;
  }
  std::uint32_t tag_bits(std::uint32_t slot) const {
    return index_bits_ >= 32 ? 0 : slot >> index_bits_;
  }
  bool tag_matches(std::uint32_t slot, std::uint32_t tag) const {
    return index_bits_ >= 32 || (slot >> index_bits_) == tag;
  }
  std::uint32_t make_slot(std::uint32_t tag, std::uint32_t index) const {
    return index_bits_ >= 32 ? index + 1 : ((tag << index_bits_) | (index + 1));
  }
  // Word-wise compare; both sides have 8 readable bytes past the state.
  bool same(std::uint32_t index, const std::uint8_t* state) const {
    return same_bytes((*this)[index], state);
  }
  bool same_bytes(const std::uint8_t* a, const std::uint8_t* state) const {
    std::size_t i = 0;
    for (; i + 8 <= bytes_; i += 8) {
      std::uint64_t x, y;
      std::memcpy(&x, a + i, 8);
      std::memcpy(&y, state + i, 8);
      if (x != y) return false;
    }
    if (i == bytes_) return true;
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, state + i, 8);
    return ((x ^ y) & tail_mask_) == 0;
  }

  std::size_t bytes_;
  std::uint64_t tail_mask_;  // the bytes of the last partial word that belong to the state
  std::size_t size_ = 0;
  unsigned block_shift_;  // states per block = 2^block_shift_
  std::uint32_t block_mask_;
  std::vector<detail::PageBuffer> blocks_;
  detail::PageBuffer slot_memory_;
  std::uint32_t* slots_ = nullptr;
  std::size_t slot_count_ = 0;
  std::uint64_t slot_mask_ = 0;
  unsigned index_bits_ = 0;  // low bits of a slot that hold index + 1
  std::uint32_t index_mask_ = 0;
  std::uint32_t generation_ = 0;  // bumped when the table grows
};

}  // namespace pfnav::petri
