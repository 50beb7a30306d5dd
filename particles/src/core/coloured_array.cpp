#include "core/coloured_array.hpp"

#include <atomic>
#include <cstdint>

namespace kiln::particles::dem {

namespace {

constexpr std::uintptr_t kPage = 4096, kLine = 64;
// 64 colours of one cache line each span the page: 64 consecutive buffers never share an offset.
constexpr std::uintptr_t kColours = kPage / kLine;
std::atomic<std::uintptr_t> next_colour{0};

// The buffer starts at most a page past the first line that leaves room for the raw pointer.
std::size_t padded(std::size_t bytes) { return bytes + kPage + kLine; }

}  // namespace

void* coloured_allocate(std::size_t bytes) {
  if (bytes < kColourMinBytes) return ::operator new(bytes);
  auto* raw = static_cast<std::byte*>(::operator new(padded(bytes)));
  const std::uintptr_t colour = next_colour.fetch_add(1, std::memory_order_relaxed) % kColours;
  const auto at = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t first = (at + sizeof(void*) + kLine - 1) & ~(kLine - 1);
  const std::uintptr_t start = first + ((colour * kLine - first) & (kPage - 1));  // start = colour lines mod page
  auto* p = reinterpret_cast<std::byte*>(start);
  reinterpret_cast<std::byte**>(p)[-1] = raw;
  return p;
}

void coloured_deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < kColourMinBytes) {
    ::operator delete(p);
    return;
  }
  ::operator delete(static_cast<std::byte**>(p)[-1]);
}

}  // namespace kiln::particles::dem
