#include "session/buffer_pool.hpp"

namespace kiln::bridge::detail {

std::shared_ptr<double[]> BufferPool::get(std::size_t values) {
  std::unique_ptr<double[]> block;
  {
    std::lock_guard lock(mutex_);
    if (auto it = free_.find(values); it != free_.end()) {
      block = std::move(it->second);
      free_.erase(it);
    }
  }
  if (!block) block = std::make_unique_for_overwrite<double[]>(values);
  std::weak_ptr<BufferPool> pool = weak_from_this();
  return std::shared_ptr<double[]>(block.release(), [pool, values](double* p) {
    if (auto alive = pool.lock())
      alive->put_back(values, p);
    else
      delete[] p;
  });
}

void BufferPool::put_back(std::size_t values, double* block) noexcept {
  std::unique_ptr<double[]> owned(block);
  std::lock_guard lock(mutex_);
  if (free_.count(values) < max_free_per_size) free_.emplace(values, std::move(owned));
}

std::size_t BufferPool::free_buffers() const {
  std::lock_guard lock(mutex_);
  return free_.size();
}

}  // namespace kiln::bridge::detail
