#pragma once
// A compact set of fixed-size byte strings (packed markings) with dense indices.
//
// Layout, and why: states live back to back in blocks of 4–8 MiB (no per-state header, no
// pointer, no vector doubling), so a state costs exactly its packed size there. The
// index is an open-addressing table of 32-bit slots with linear probing; a slot holds the
// state's index + 1 in its low bits and, in the bits the index does not need, a tag taken from
// the hash, so that almost every probe that would miss is rejected without touching the state
// bytes. The table grows at 80 % load. Insertion order is breadth-first order: the store is its
// own BFS queue.

#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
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
  std::pair<std::uint32_t, bool> insert_hashed(const std::uint8_t* state, std::uint64_t h);
  // Memory-level parallelism for a batch of lookups: first touch the home slots of all, then
  // the state bytes of each one's first tag match, then insert them in order.
  void prefetch_slot(std::uint64_t h) const { __builtin_prefetch(&slots_[h & slot_mask_]); }
  void prefetch_candidate(std::uint64_t h) const;
  std::optional<std::uint32_t> find(const std::uint8_t* state) const;
  const std::uint8_t* operator[](std::uint32_t i) const {
    return blocks_[i >> block_shift_].data() + std::size_t{i & block_mask_} * bytes_;
  }
  std::size_t size() const { return size_; }
  std::size_t state_bytes() const { return bytes_; }
  // Bytes held by states and the index table together (the pages touched; the unused tail of
  // the last block is reserved address space only).
  std::size_t memory_bytes() const;

  // A multiply-xorshift hash over 8-byte words (the state has 8 readable bytes past its end).
  std::uint64_t hash(const std::uint8_t* s) const {
    constexpr std::uint64_t kMul1 = 0x9E3779B97F4A7C15ull;
    constexpr std::uint64_t kMul2 = 0xD6E8FEB86659FD93ull;
    std::uint64_t h = 0x243F6A8885A308D3ull ^ bytes_;
    for (std::size_t i = 0; i < bytes_; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, s + i, 8);
      if (i + 8 > bytes_) w &= tail_mask_;
      h = (h ^ w) * kMul1;
      h ^= h >> 29;
    }
    h *= kMul2;
    h ^= h >> 32;
    return h;
  }

 private:
  void grow();
  void allocate_slots(std::size_t count);
  std::uint32_t tag_of(std::uint64_t h) const {
    return index_bits_ >= 32 ? 0 : static_cast<std::uint32_t>(h >> 32) >> index_bits_;
  }
  bool tag_matches(std::uint32_t slot, std::uint32_t tag) const {
    return index_bits_ >= 32 || (slot >> index_bits_) == tag;
  }
  std::uint32_t make_slot(std::uint32_t tag, std::uint32_t index) const {
    return index_bits_ >= 32 ? index + 1 : ((tag << index_bits_) | (index + 1));
  }
  // Word-wise compare; both sides have 8 readable bytes past the state.
  bool same(std::uint32_t index, const std::uint8_t* state) const {
    const std::uint8_t* a = (*this)[index];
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
};

}  // namespace pfnav::petri
