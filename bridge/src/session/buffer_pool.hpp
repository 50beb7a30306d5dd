#pragma once
// Recycles outgoing field buffers: a buffer goes back to the pool when the last holder (usually
// libzmq, once it has written the frame) lets go, so steady windows allocate nothing.
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace kiln::bridge::detail {

class BufferPool : public std::enable_shared_from_this<BufferPool> {
 public:
  static std::shared_ptr<BufferPool> create() { return std::shared_ptr<BufferPool>(new BufferPool()); }
  /// A buffer of `values` doubles (contents unspecified).
  std::shared_ptr<double[]> get(std::size_t values);
  [[nodiscard]] std::size_t free_buffers() const;

 private:
  BufferPool() = default;
  void put_back(std::size_t values, double* block) noexcept;
  mutable std::mutex mutex_;
  std::multimap<std::size_t, std::unique_ptr<double[]>> free_;
  static constexpr std::size_t max_free_per_size = 64;
};

}  // namespace kiln::bridge::detail
