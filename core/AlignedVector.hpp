#pragma once
// std::vector whose data start on a 64-byte boundary (one cache line, one AVX-512 vector): a
// vectorised loop over such an array that starts at a multiple of 8 doubles loads and stores whole
// lines instead of two halves (engines/LatticeBonds.cpp: 0.9x time of the coefficient loop).
#include <cstddef>
#include <new>
#include <vector>

namespace spall {

template <class T> struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U> CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U> bool operator==(const CacheLineAllocator<U>&) const { return true; }
};

template <class T> using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

} // namespace spall
