#pragma once
// An allocator for the solver tables: blocks of 1 MB and more are 2 MB aligned and advised to the
// kernel as huge pages (where transparent huge pages are in "madvise" mode). A 35 MB table then
// takes 18 page faults to fill instead of ~9000 (the cache load is mostly page faults), and the
// searches' random accesses miss the TLB far less. Small blocks come from operator new.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace bimanip::cube {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kLarge = std::size_t{1} << 20;

  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>& /*other*/) {}

  T* allocate(std::size_t n) {
    if (n * sizeof(T) < kLarge) return static_cast<T*>(::operator new(n * sizeof(T)));
    const std::size_t bytes = (n * sizeof(T) + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, bytes);
    if (p == nullptr) throw std::bad_alloc();
    ::madvise(p, bytes, MADV_HUGEPAGE);  // advice only: ignored where unsupported
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kLarge) return ::operator delete(p);
    std::free(p);
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>& /*other*/) const {
    return true;
  }
};

}  // namespace bimanip::cube
