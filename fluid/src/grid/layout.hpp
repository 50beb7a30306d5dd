#pragma once
// Index arithmetic of a padded Cartesian block: n[d] interior cells per direction plus `ghost`
// layers on each side, x fastest. Every field of the fluid solver (cell values and the face values
// of the staggered velocity, stored at the lower face of the cell with the same index) uses it.
#include <array>
#include <cstddef>
#include <cstdint>

namespace kiln::fluid {

struct Layout {
  std::array<int, 3> n{1, 1, 1};
  int ghost = 2;
  std::array<std::ptrdiff_t, 3> stride{1, 1, 1};
  std::size_t size = 0;

  static Layout make(std::array<int, 3> counts, int ghost_layers) {
    Layout l;
    l.n = counts;
    l.ghost = ghost_layers;
    const std::ptrdiff_t nx = counts[0] + 2 * ghost_layers;
    const std::ptrdiff_t ny = counts[1] + 2 * ghost_layers;
    const std::ptrdiff_t nz = counts[2] + 2 * ghost_layers;
    l.stride = {1, nx, nx * ny};
    l.size = static_cast<std::size_t>(nx * ny * nz);
    return l;
  }
  /// Padded index of cell (i, j, k); interior cells have 0 <= i < n[0], ghosts reach -ghost.
  [[nodiscard]] std::ptrdiff_t at(int i, int j, int k) const {
    return (i + ghost) + (j + ghost) * stride[1] + (k + ghost) * stride[2];
  }
  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  /// Compact index (no ghosts, x fastest): the order of every array the solver hands out.
  [[nodiscard]] std::size_t compact(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
  }
};

/// Index range [begin, end) of the planes k = 0 .. n[2] (the interior planes plus the plane of the
/// upper z faces), ghost rows in x and y included. Per-step whole-array work uses it instead of the
/// full padded array: for a one-layer (pseudo-2-D) block that is 2 planes instead of 5.
struct IndexRange {
  std::size_t begin, end;
};
inline IndexRange active_planes(const Layout& l) {
  return {static_cast<std::size_t>(l.ghost * l.stride[2]), static_cast<std::size_t>((l.n[2] + l.ghost + 1) * l.stride[2])};
}

/// Threads pay only on blocks of some size: below it the loops run serially (a parallel region
/// on a busy two-core machine can cost more than the whole loop).
inline bool worth_threads(const Layout& l) { return l.cells() >= 8192; }

/// Calls f(i, j, k, padded_index) for every interior cell, z outermost.
template <class F>
void for_each_cell(const Layout& l, F&& f) {
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j) {
      std::ptrdiff_t p = l.at(0, j, k);
      for (int i = 0; i < l.n[0]; ++i, ++p) f(i, j, k, p);
    }
}

/// Calls f(side, {i, j, k}, padded face index) for every face of direction d on the domain's
/// boundary: side 0 at index 0 along d (the min side), side 1 at n[d] (the max side). Serial, in one
/// fixed order, so sums over it (the books) do not depend on threads.
template <class F>
void for_each_boundary_face(const Layout& l, int d, F&& f) {
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  for (int side = 0; side < 2; ++side) {
    std::array<int, 3> c{};
    c[d] = side == 0 ? 0 : l.n[d];
    for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
      for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1]) f(side, c, static_cast<std::size_t>(l.at(c[0], c[1], c[2])));
  }
}

/// Calls f(j, k, padded index of cell (0, j, k)) for every row of interior cells, rows in parallel.
template <class F>
void for_each_row(const Layout& l, F&& f) {
#pragma omp parallel for collapse(2) schedule(static) if (worth_threads(l))
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j) f(j, k, static_cast<std::size_t>(l.at(0, j, k)));
}

/// Calls f({i, j, k}, padded index) for every face of direction d: indices 0..n[d] along d, or
/// 0..n[d]-1 when d is periodic (face n[d] is then the image of face 0). Rows in parallel.
template <class F>
void for_each_face(const Layout& l, int d, bool periodic, F&& f) {
  std::array<int, 3> hi = l.n;
  if (!periodic) hi[d] += 1;
#pragma omp parallel for collapse(2) schedule(static) if (worth_threads(l))
  for (int k = 0; k < hi[2]; ++k)
    for (int j = 0; j < hi[1]; ++j)
      for (int i = 0; i < hi[0]; ++i) f(std::array<int, 3>{i, j, k}, static_cast<std::size_t>(l.at(i, j, k)));
}

}  // namespace kiln::fluid
