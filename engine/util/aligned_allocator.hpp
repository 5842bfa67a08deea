#pragma once
// A std::allocator that aligns every allocation to `Alignment` bytes: the
// palette a render loop samples each frame sits on cache lines, as
// skin::skinFast wants it (otherwise it copies the palette, every call).
#include <cstddef>
#include <new>

namespace skinview {

template <typename T, std::size_t Alignment>
struct AlignedAllocator {
  static_assert(Alignment >= alignof(T) && (Alignment & (Alignment - 1)) == 0);
  using value_type = T;
  template <typename U>
  struct rebind {
    using other = AlignedAllocator<U, Alignment>;
  };

  AlignedAllocator() = default;
  template <typename U>
  AlignedAllocator(const AlignedAllocator<U, Alignment>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(Alignment)));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(Alignment)); }

  template <typename U>
  bool operator==(const AlignedAllocator<U, Alignment>&) const noexcept {
    return true;
  }
};

// 64 bytes: one cache line, one glm::mat4.
template <typename T>
using CacheLineAllocator = AlignedAllocator<T, 64>;

}  // namespace skinview
