#pragma once
// Ghost layers of padded arrays: periodic directions copy their image, other sides follow a rule.
// Directions are filled one after another over the whole padded extent, so edges and corners of
// the ghost frame end up consistent.
#include <array>
#include <vector>

#include "grid/layout.hpp"

namespace kiln::fluid {

enum class GhostRule { zero, copy_nearest, keep };

template <class T>
void fill_ghosts(const Layout& l, const std::array<bool, 3>& periodic, std::vector<T>& a, GhostRule rule) {
  const int g = l.ghost;
  for (int d = 0; d < 3; ++d) {
    if (!periodic[d] && rule == GhostRule::keep) continue;
    // a single non-periodic layer (pseudo-2-D): nothing reads across it, its ghosts keep their values
    if (!periodic[d] && l.n[d] == 1) continue;
    const int e1 = (d + 1) % 3;
    const int e2 = (d + 2) % 3;
    const int nd = l.n[d];
    for (int b = -g; b < l.n[e2] + g; ++b)
      for (int a_ = -g; a_ < l.n[e1] + g; ++a_) {
        std::array<int, 3> idx{};
        idx[e1] = a_;
        idx[e2] = b;
        auto at = [&](int i) {
          idx[d] = i;
          return static_cast<std::size_t>(l.at(idx[0], idx[1], idx[2]));
        };
        for (int s = 1; s <= g; ++s) {
          const auto lo = at(-s);
          const auto hi = at(nd - 1 + s);
          if (periodic[d]) {
            a[lo] = a[at(((nd - s) % nd + nd) % nd)];
            a[hi] = a[at((s - 1) % nd)];
          } else if (rule == GhostRule::zero) {
            a[lo] = T{};
            a[hi] = T{};
          } else if (rule == GhostRule::copy_nearest) {
            a[lo] = a[at(0)];
            a[hi] = a[at(nd - 1)];
          }
        }
      }
  }
}

/// Periodic copies only (for face arrays: the face with index n[d] is the image of face 0).
template <class T>
void fill_periodic(const Layout& l, const std::array<bool, 3>& periodic, std::vector<T>& a) {
  fill_ghosts(l, periodic, a, GhostRule::keep);
}

}  // namespace kiln::fluid
