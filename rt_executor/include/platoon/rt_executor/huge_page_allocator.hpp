#pragma once
// An allocator for large, freshly written buffers (recordings, the Python module's columns):
// blocks of 2 MiB or more are 2 MiB-aligned and advised MADV_HUGEPAGE, so the kernel faults
// them in 2 MiB at a time. On the VM of docs/benchmarks.md a first touch costs ~12 µs per 4 KiB
// page (30 ms per 10 MiB) and ~1 ms per 10 MiB in huge pages. Smaller blocks come from malloc.
// Where transparent huge pages are off, the advice is ignored and nothing else changes.
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace platoon::rt {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    void* p = nullptr;
    if (bytes >= kHuge) {
      const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
      p = std::aligned_alloc(kHuge, rounded);
      if (p) ::madvise(p, rounded, MADV_HUGEPAGE);
    } else {
      p = std::malloc(bytes ? bytes : 1);
    }
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace platoon::rt
