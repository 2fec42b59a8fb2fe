#pragma once
// An array of trivially copyable values that grows without copying: its memory comes straight
// from mmap and grows by mremap, which moves page tables, not bytes. A reachability graph's
// edge list is the largest thing an exploration writes (hundreds of MiB); grown as a
// std::vector it was copied at every doubling and every new buffer faulted in again, which
// cost as much as the exploration itself.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <type_traits>
#include <utility>

namespace pfnav::petri::detail {

// Maps (old == nullptr) or remaps a region to `new_bytes`, advised to use huge pages; throws
// std::bad_alloc when the kernel refuses.
void* remap_region(void* old, std::size_t old_bytes, std::size_t new_bytes);
void unmap_region(void* region, std::size_t bytes);

template <typename T>
class GrowableArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  GrowableArray() = default;
  ~GrowableArray() { unmap_region(data_, capacity_ * sizeof(T)); }
  GrowableArray(GrowableArray&& other) noexcept { swap(other); }
  GrowableArray& operator=(GrowableArray&& other) noexcept {
    swap(other);
    return *this;
  }
  GrowableArray(const GrowableArray&) = delete;
  GrowableArray& operator=(const GrowableArray&) = delete;

  void push_back(T value) {
    if (size_ == capacity_) grow(size_ + 1);
    data_[size_++] = value;
  }
  void append(const T* first, const T* last) {
    const auto n = static_cast<std::size_t>(last - first);
    if (size_ + n > capacity_) grow(size_ + n);
    for (std::size_t i = 0; i < n; ++i) data_[size_ + i] = first[i];
    size_ += n;
  }
  // n more elements, to be written through data() (by several threads at once: the memory is
  // there before they start). They read as zero until written (fresh pages are zeroed).
  void extend(std::size_t n) {
    if (size_ + n > capacity_) grow(size_ + n);
    size_ += n;
  }
  T* data() { return data_; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  std::span<const T> view() const { return {data_, size_}; }
  // The bytes in use (the mapped tail beyond them is untouched, so costs no memory).
  std::size_t bytes() const { return size_ * sizeof(T); }

  friend bool operator==(const GrowableArray& a, const GrowableArray& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  void grow(std::size_t at_least) {
    std::size_t capacity = capacity_ == 0 ? kInitial : capacity_;
    while (capacity < at_least) capacity *= 2;
    data_ = static_cast<T*>(remap_region(data_, capacity_ * sizeof(T), capacity * sizeof(T)));
    capacity_ = capacity;
  }
  void swap(GrowableArray& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
  }

  static constexpr std::size_t kInitial = 4096 / sizeof(T);
  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace pfnav::petri::detail
