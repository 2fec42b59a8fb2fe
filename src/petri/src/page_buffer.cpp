#include "pfnav/petri/page_buffer.hpp"

#include <sys/mman.h>

#include <new>
#include <utility>

#include "pfnav/petri/growable_array.hpp"

namespace pfnav::petri::detail {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}

PageBuffer::PageBuffer(std::size_t bytes) : size_(bytes) {
  if (bytes == 0) return;
  // Large buffers get a 2 MiB-aligned start so that the kernel can back them with huge pages.
  const bool huge = bytes >= kHugePage;
  mapping_size_ = huge ? bytes + kHugePage : bytes;
  mapping_ =
      mmap(nullptr, mapping_size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapping_ == MAP_FAILED) {
    mapping_ = nullptr;
    throw std::bad_alloc();
  }
  auto start = reinterpret_cast<std::uintptr_t>(mapping_);
  if (huge) {
    start = (start + kHugePage - 1) & ~(kHugePage - 1);
    madvise(reinterpret_cast<void*>(start), bytes, MADV_HUGEPAGE);
  }
  data_ = reinterpret_cast<std::uint8_t*>(start);
}

PageBuffer::~PageBuffer() {
  if (mapping_ != nullptr) munmap(mapping_, mapping_size_);
}

void PageBuffer::swap(PageBuffer& other) noexcept {
  std::swap(data_, other.data_);
  std::swap(size_, other.size_);
  std::swap(mapping_, other.mapping_);
  std::swap(mapping_size_, other.mapping_size_);
}

void* remap_region(void* old, std::size_t old_bytes, std::size_t new_bytes) {
  void* region = old == nullptr ? mmap(nullptr, new_bytes, PROT_READ | PROT_WRITE,
                                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0)
                                : mremap(old, old_bytes, new_bytes, MREMAP_MAYMOVE);
  if (region == MAP_FAILED) throw std::bad_alloc();
  if (new_bytes >= kHugePage) madvise(region, new_bytes, MADV_HUGEPAGE);
  return region;
}

void unmap_region(void* region, std::size_t bytes) {
  if (region != nullptr) munmap(region, bytes);
}

}  // namespace pfnav::petri::detail
