#pragma once
// std::vector with an allocator that starts each large buffer at a different offset inside its
// memory page ("cache colouring").
//
// Why: the DEM keeps ~30 per-particle arrays and walks many of them at the same index in one
// loop (the Verlet pass reads and writes 23). Past glibc's mmap threshold every buffer comes from
// its own mmap and starts 16 bytes into a page, so element s of every array has the same address
// modulo 4 KiB: the streams share one L1 set (8 ways) and the loads falsely wait on the stores to
// the other arrays (4K aliasing). On the 198,000-particle bed a particle-step cost 410 ns of CPU
// with glibc's buffers and 275 ns with these (18,000 particles, whose buffers the heap staggers:
// 256 ns either way; bench/dem/RESULTS.md, 2026-12-14).
// Buffers below kColourMinBytes come from plain operator new (the heap already staggers them).
#include <cstddef>
#include <new>
#include <vector>

namespace kiln::particles::dem {

inline constexpr std::size_t kColourMinBytes = 64 * 1024;

/// Storage of `bytes` (64-byte aligned) whose offset in its page steps by one cache line per call.
void* coloured_allocate(std::size_t bytes);
/// Frees storage from coloured_allocate; `bytes` must be the size it was asked for.
void coloured_deallocate(void* p, std::size_t bytes) noexcept;

template <class T>
struct ColouredAllocator {
  using value_type = T;
  ColouredAllocator() noexcept = default;
  template <class U>
  ColouredAllocator(const ColouredAllocator<U>&) noexcept {}  // NOLINT: rebinding, as std::allocator

  T* allocate(std::size_t n) { return static_cast<T*>(coloured_allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { coloured_deallocate(p, n * sizeof(T)); }
  friend bool operator==(const ColouredAllocator&, const ColouredAllocator&) noexcept { return true; }
};

/// The container of every per-particle and per-pair array of the DEM.
template <class T>
using Array = std::vector<T, ColouredAllocator<T>>;

}  // namespace kiln::particles::dem
