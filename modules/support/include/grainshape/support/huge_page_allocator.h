#pragma once
// An allocator for the large working arrays of one mesh (half-edges, grid entries, welding tables): blocks
// of 4 MiB or more are mapped 2 MiB-aligned and marked MADV_HUGEPAGE (Linux transparent huge pages, in their usual
// "madvise" mode), so that first touching them costs one page fault per 2 MiB instead of one per 4 KiB —
// on a 1.3M-face mesh some 100,000 faults, a large share of the run time on virtual machines. Smaller
// blocks, and other systems, use operator new. The contents and every result are unchanged.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace grainshape::internal {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {} // NOLINT: rebinding, as std::allocator

  static constexpr std::size_t huge = std::size_t{2} << 20;
  static constexpr std::size_t threshold = std::size_t{4} << 20;

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= threshold) {
      // Mapped directly (not from malloc's heap, which would keep the pages after the free), 2 MiB-aligned
      // by mapping one huge page more and unmapping the ends.
      const std::size_t rounded = (bytes + huge - 1) / huge * huge;
      void* raw = ::mmap(nullptr, rounded + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (raw == MAP_FAILED) throw std::bad_alloc();
      char* base = static_cast<char*>(raw);
      char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(base) + huge - 1) / huge * huge);
      if (p > base) ::munmap(base, static_cast<std::size_t>(p - base));
      if (const std::size_t tail = static_cast<std::size_t>(base + rounded + huge - (p + rounded)); tail > 0)
        ::munmap(p + rounded, tail);
      ::madvise(p, rounded, MADV_HUGEPAGE); // advice only: a refusal leaves ordinary pages
      return reinterpret_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (const std::size_t bytes = n * sizeof(T); bytes >= threshold) {
      ::munmap(static_cast<void*>(p), (bytes + huge - 1) / huge * huge);
      return;
    }
#endif
    ::operator delete(p);
    (void)n;
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

/// A std::vector whose large buffers use HugePageAllocator.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace grainshape::internal
