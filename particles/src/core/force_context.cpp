#include "core/force_context.hpp"

#include <algorithm>

namespace kiln::particles::dem {

void ForceBuffers::resize(int thread_count, std::size_t slots) {
  threads = std::max(1, thread_count);
  extra.resize(static_cast<std::size_t>(threads - 1));
  for (auto& b : extra) {
    for (auto* v : {&b.fx, &b.fy, &b.fz, &b.tx, &b.ty, &b.tz}) v->assign(slots, 0.0);
    b.lo = 0;
    b.hi = -1;
  }
}

void ForceBuffers::balance(const PairList& pairs) {
  const auto owners = static_cast<std::int64_t>(pairs.owners());
  split.assign(static_cast<std::size_t>(threads) + 1, owners);
  split[0] = 0;
  for (int q = 1; q < threads; ++q) {
    const auto target = static_cast<std::int32_t>(static_cast<double>(pairs.size()) * q / threads);
    split[static_cast<std::size_t>(q)] =
        std::lower_bound(pairs.offset.begin(), pairs.offset.end() - 1, target) - pairs.offset.begin();
  }
}

void ForceBuffers::reduce(ParticleArrays& p, std::int64_t s0, std::int64_t s1) {
  for (auto& b : extra) {
    const std::int64_t lo = std::max(s0, b.lo), hi = std::min(s1 - 1, b.hi);
    for (std::int64_t s = lo; s <= hi; ++s) {
      const auto k = static_cast<std::size_t>(s);
      p.fx[k] += b.fx[k]; p.fy[k] += b.fy[k]; p.fz[k] += b.fz[k];
      p.tx[k] += b.tx[k]; p.ty[k] += b.ty[k]; p.tz[k] += b.tz[k];
      b.fx[k] = b.fy[k] = b.fz[k] = b.tx[k] = b.ty[k] = b.tz[k] = 0.0;
    }
  }
}

}  // namespace kiln::particles::dem
