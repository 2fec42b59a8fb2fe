#pragma once
// Zeroed memory straight from mmap, advised to use transparent huge pages. The state store's
// table and blocks are hundreds of MiB of random accesses: with 4 KiB pages nearly every probe
// is also a TLB miss (a costly nested page walk in a VM); 2 MiB pages remove most of them.
// Untouched pages cost nothing, so a block can be reserved generously.

#include <cstddef>
#include <cstdint>

namespace pfnav::petri::detail {

class PageBuffer {
 public:
  PageBuffer() = default;
  explicit PageBuffer(std::size_t bytes);
  ~PageBuffer();
  PageBuffer(PageBuffer&& other) noexcept { swap(other); }
  PageBuffer& operator=(PageBuffer&& other) noexcept {
    swap(other);
    return *this;
  }
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;

  std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  void swap(PageBuffer& other) noexcept;
  std::uint8_t* data_ = nullptr;  // aligned start
  std::size_t size_ = 0;
  void* mapping_ = nullptr;
  std::size_t mapping_size_ = 0;
};

}  // namespace pfnav::petri::detail
