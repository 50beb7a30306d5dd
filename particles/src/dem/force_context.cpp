#include "dem/force_context.hpp"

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

}  // namespace kiln::particles::dem
