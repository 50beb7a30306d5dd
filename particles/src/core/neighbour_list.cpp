#include "core/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kiln::particles::dem {

namespace {

struct Offset {
  int dx, dy, dz;
};

// The 13 forward neighbours of a cell: together with the cell itself each pair of adjacent cells
// is visited exactly once.
constexpr auto forward_offsets() {
  std::array<Offset, 13> o{};
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0)) o[k++] = {dx, dy, dz};
  return o;
}
constexpr auto kForward = forward_offsets();

}  // namespace

std::int64_t CellGrid::cell_of(double x, double y, double z) const noexcept {
  const double c[3] = {x, y, z};
  const double o[3] = {origin_.x, origin_.y, origin_.z};
  std::int64_t idx[3];
  for (int d = 0; d < 3; ++d) {
    auto i = static_cast<std::int64_t>(std::floor((c[d] - o[d]) * inv_size_[d]));
    idx[d] = std::clamp<std::int64_t>(i, 0, n_[d] - 1);
  }
  const int a0 = axis_[0], a1 = axis_[1], a2 = axis_[2];
  return idx[a0] + n_[a0] * (idx[a1] + static_cast<std::int64_t>(n_[a1]) * idx[a2]);
}

std::vector<std::int32_t> CellGrid::sort(const ParticleArrays& p, const Domain& domain, double min_cell) {
  const std::size_t np = p.size();
  const Array<double>* coord[3] = {&p.x, &p.y, &p.z};
  double lo[3], extent[3];
  for (int d = 0; d < 3; ++d) {
    periodic_[d] = domain.periodic[d];
    if (periodic_[d]) {
      lo[d] = Domain::component(domain.lo, d);
      extent[d] = domain.length(d);
      const int n = static_cast<int>(std::floor(extent[d] / min_cell));
      if (n < 3)
        throw std::invalid_argument("periodic length " + std::to_string(extent[d]) + " m in direction " +
                                    std::string(1, "xyz"[d]) + " holds fewer than 3 neighbour cells of " +
                                    std::to_string(min_cell) + " m (largest diameter + skin); widen the box");
      n_[d] = n;
    } else {
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (double c : *coord[d]) { mn = std::min(mn, c); mx = std::max(mx, c); }
      if (np == 0) { mn = 0; mx = 0; }
      lo[d] = mn;
      extent[d] = mx - mn;
      // Bounded before the cast (a particle thousands of km away, or not a number, would overflow
      // an int); the cap below coarsens such a grid anyway.
      const double cells = std::floor(extent[d] / min_cell);
      n_[d] = static_cast<int>(std::isfinite(cells) ? std::clamp(cells, 0.0, 1073741824.0) : 0.0) + 1;
    }
  }
  // A particle that flew far away must not blow up the grid: cap the cell count at 32 per particle
  // by halving the direction with the most cells, one at a time. The cap is that high for sparse
  // and long domains (a pneumatic line: 12,600 pellets over 7 m need 41 cells of the minimum size
  // per pellet at t = 0.87 s), where coarser cells hold more particles and the pair search, which
  // tests every particle of the 27 cells around each one, grows with their size: 3.1e6 distance
  // tests at 4 cells per pellet, halving all three directions at once as before, against 4.1e5 now
  // (the empty cells cost a few ns each per rebuild; bench/coupled/README.md).
  const double cap = std::max(64.0, cells_per_particle_cap * static_cast<double>(np));
  for (int guard = 0; guard < 192 && static_cast<double>(n_[0]) * n_[1] * n_[2] > cap; ++guard) {
    int most = -1;
    for (int d = 0; d < 3; ++d)
      if (!periodic_[d] && n_[d] > 1 && (most < 0 || n_[d] > n_[most])) most = d;
    if (most < 0) break;
    n_[most] = (n_[most] + 1) / 2;
  }
  // The direction with the most cells varies slowest: neighbours along it then lie fewer slots
  // apart in the sorted order than they would along the other two (long flat beds, tall silos).
  axis_ = {0, 1, 2};
  std::stable_sort(axis_.begin(), axis_.end(), [&](int a, int b) { return n_[a] < n_[b]; });
  origin_ = {lo[0], lo[1], lo[2]};
  for (int d = 0; d < 3; ++d) {
    const double size = periodic_[d] ? extent[d] / n_[d] : std::max(min_cell, extent[d] / n_[d]);
    inv_size_[d] = 1.0 / size;
  }

  const std::size_t ncell = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  std::vector<std::int64_t> cell(np);
#pragma omp parallel for schedule(static)
  for (std::size_t s = 0; s < np; ++s) cell[s] = cell_of(p.x[s], p.y[s], p.z[s]);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t s = 0; s < np; ++s) ++cell_start_[static_cast<std::size_t>(cell[s]) + 1];
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::int32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  std::vector<std::int32_t> order(np);
  for (std::size_t s = 0; s < np; ++s) order[static_cast<std::size_t>(next[static_cast<std::size_t>(cell[s])]++)] =
      static_cast<std::int32_t>(s);
  return order;
}

void CellGrid::build_pairs(const ParticleArrays& p, const Domain& domain, double skin, PairList& out) const {
  const std::size_t np = p.size();
  // Logical axes k = 0, 1, 2 (fastest to slowest in the cell index) are physical axes axis_[k].
  const int m[3] = {n_[axis_[0]], n_[axis_[1]], n_[axis_[2]]};
  const bool per[3] = {periodic_[axis_[0]], periodic_[axis_[1]], periodic_[axis_[2]]};
  std::vector<std::int32_t> count(np + 1, 0);
  // Visits the candidates of every owner in cell order; `emit(owner, partner, image)` for each pair.
  auto visit = [&](std::int64_t c, auto&& emit) {
    const std::int32_t b = cell_start_[static_cast<std::size_t>(c)], e = cell_start_[static_cast<std::size_t>(c) + 1];
    if (b == e) return;  // most cells of a sparse domain are empty
    const int l[3] = {static_cast<int>(c % m[0]), static_cast<int>((c / m[0]) % m[1]), static_cast<int>(c / (m[0] * m[1]))};
    for (std::int32_t i = b; i < e; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i] + skin;
      auto check = [&](std::int32_t j, std::uint8_t img, const Vec3& shift) {
        const double dx = p.x[j] + shift.x - xi, dy = p.y[j] + shift.y - yi, dz = p.z[j] + shift.z - zi;
        const double cut = ri + p.radius[j];
        if (dx * dx + dy * dy + dz * dz < cut * cut) emit(i, j, img);
      };
      for (std::int32_t j = i + 1; j < e; ++j) check(j, Domain::no_image, Vec3{});
      for (const auto& o : kForward) {
        int jl[3] = {l[0] + o.dx, l[1] + o.dy, l[2] + o.dz};
        int sp[3] = {0, 0, 0};  // periodic shift per physical axis
        bool skip = false;
        for (int k = 0; k < 3 && !skip; ++k) {
          if (jl[k] >= 0 && jl[k] < m[k]) continue;
          if (!per[k]) { skip = true; continue; }
          const int sgn = jl[k] < 0 ? -1 : 1;
          jl[k] -= sgn * m[k];
          sp[axis_[k]] = sgn;
        }
        if (skip) continue;
        const std::uint8_t img = Domain::image_code(sp[0], sp[1], sp[2]);
        const Vec3 shift = img == Domain::no_image ? Vec3{} : domain.image_shift(img);
        const std::size_t cj = static_cast<std::size_t>(jl[0] + m[0] * (jl[1] + static_cast<std::int64_t>(m[1]) * jl[2]));
        for (std::int32_t j = cell_start_[cj]; j < cell_start_[cj + 1]; ++j) check(j, img, shift);
      }
    }
  };
  const auto ncell = static_cast<std::int64_t>(cells());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t c = 0; c < ncell; ++c) visit(c, [&](std::int32_t i, std::int32_t, std::uint8_t) { ++count[i + 1]; });
  for (std::size_t s = 0; s < np; ++s) count[s + 1] += count[s];
  out.offset.assign(count.begin(), count.end());
  const auto total = static_cast<std::size_t>(count[np]);
  out.partner.resize(total);
  out.image.resize(total);
  out.history.assign(total * static_cast<std::size_t>(out.stride), 0.0);
  if (out.keep_normal_force) out.normal_force.assign(total, 0.0);
  if (out.keep_bridges) out.bridge.assign(total, 0.0);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t c = 0; c < ncell; ++c) {
    visit(c, [&](std::int32_t i, std::int32_t j, std::uint8_t img) {
      const auto k = static_cast<std::size_t>(count[i]++);
      out.partner[k] = j;
      out.image[k] = img;
    });
  }
}

namespace {

// Finds partner `who` in the list of `owner` of `old`; returns the pair index or -1.
std::int64_t find_pair(const PairList& old, std::int32_t owner, std::int32_t who) {
  for (std::int32_t k = old.offset[owner]; k < old.offset[owner + 1]; ++k)
    if (old.partner[static_cast<std::size_t>(k)] == who) return k;
  return -1;
}

}  // namespace

void carry_pair_history(const PairList& old, const std::vector<std::int32_t>& old_of_new, PairList& fresh) {
  const auto stride = static_cast<std::size_t>(fresh.stride);
  const auto owners = static_cast<std::int64_t>(fresh.owners());
#pragma omp parallel for schedule(static)
  for (std::int64_t n = 0; n < owners; ++n) {
    const std::int32_t on = old_of_new[static_cast<std::size_t>(n)];
    if (on < 0) continue;
    for (std::int32_t k = fresh.offset[n]; k < fresh.offset[n + 1]; ++k) {
      const std::int32_t om = old_of_new[static_cast<std::size_t>(fresh.partner[static_cast<std::size_t>(k)])];
      if (om < 0) continue;
      double* dst = &fresh.history[static_cast<std::size_t>(k) * stride];
      std::int64_t q = find_pair(old, on, om);
      double sign = 1.0;
      if (q < 0) { q = find_pair(old, om, on); sign = -1.0; }
      if (q < 0) continue;
      const double* src = &old.history[static_cast<std::size_t>(q) * stride];
      for (std::size_t h = 0; h < stride; ++h) dst[h] = h < 3 ? sign * src[h] : src[h];
      if (fresh.keep_bridges) fresh.bridge[static_cast<std::size_t>(k)] = old.bridge[static_cast<std::size_t>(q)];
    }
  }
}

void carry_wall_history(const WallList& old, const std::vector<std::int32_t>& old_of_new, WallList& fresh) {
  const auto stride = static_cast<std::size_t>(fresh.stride);
  const auto owners = static_cast<std::int64_t>(fresh.offset.size()) - 1;
#pragma omp parallel for schedule(static)
  for (std::int64_t n = 0; n < owners; ++n) {
    const std::int32_t on = old_of_new[static_cast<std::size_t>(n)];
    if (on < 0) continue;
    for (std::int32_t k = fresh.offset[n]; k < fresh.offset[n + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      for (std::int32_t q = old.offset[on]; q < old.offset[on + 1]; ++q) {
        const auto qq = static_cast<std::size_t>(q);
        if (old.wall[qq] != fresh.wall[kk] || old.element[qq] != fresh.element[kk]) continue;
        std::copy_n(&old.history[qq * stride], stride, &fresh.history[kk * stride]);
        if (fresh.keep_bridges) fresh.bridge[kk] = old.bridge[qq];
        break;
      }
    }
  }
}

}  // namespace kiln::particles::dem
