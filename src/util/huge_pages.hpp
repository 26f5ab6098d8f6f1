#pragma once
// Large pixel buffers on transparent huge pages. Touching fresh memory costs a page fault per
// 4 KiB page; on the virtual machines toptrace is measured on that is ~16 µs a fault (4 ms per MB:
// a 4K frame, 33 MB, cost ~130 ms of CPU to first write), and 2 MiB pages make it ~1/20 of that.
// The kernel gives them only to memory that asks (transparent_hugepage "madvise", Debian's
// default), so buffers of 2 MiB and more are allocated aligned to 2 MiB and advised.
#include <cstddef>
#include <cstdint>
#include <new>

namespace toptrace {

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Advises the whole 2 MiB pages inside [data, data + bytes) to be backed by huge pages (a hint:
// nothing happens where the kernel has none, or has them off). Call before the first write.
void advise_huge_pages(void* data, std::size_t bytes) noexcept;

// std::allocator for bytes, but blocks of kHugePageBytes and more come 2 MiB-aligned and advised.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageBytes) return static_cast<T*>(::operator new(bytes));
    void* p = ::operator new (bytes, std::align_val_t{kHugePageBytes});
    advise_huge_pages(p, bytes);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageBytes)
      ::operator delete(p);
    else
      ::operator delete (p, std::align_val_t{kHugePageBytes});
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace toptrace
