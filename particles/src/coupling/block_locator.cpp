// Trilinear cloud-in-cell weights on a Cartesian block (cell_locator.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "coupling/cell_locator.hpp"
#include "coupling/locators.hpp"

namespace kiln::particles::coupling {

namespace {

class BlockLocator final : public CellLocator {
 public:
  explicit BlockLocator(const bridge::CartesianBlock& b) : b_(b) {
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<std::int64_t>(b.counts[static_cast<std::size_t>(a)]);
    volume_ = b.spacing[0] * b.spacing[1] * b.spacing[2];
    cells_ = static_cast<std::size_t>(n_[0] * n_[1] * n_[2]);
    if (b.solid.size() != cells_) throw std::invalid_argument("block: solid mask size differs from the cell count");
    if (std::ranges::all_of(b.solid, [](std::uint8_t s) { return s != 0; }))
      throw std::invalid_argument("block: every cell is solid; there is no gas to couple with");
  }

  [[nodiscard]] std::size_t cells() const noexcept override { return cells_; }
  [[nodiscard]] double volume(std::size_t) const override { return volume_; }
  [[nodiscard]] bool solid(std::size_t c) const override { return b_.solid[c] != 0; }
  [[nodiscard]] std::size_t stride() const noexcept override { return 8; }

  void weights(std::span<const Vec3> xs, WeightTable& out) const override {
    out.resize(xs.size(), 8);
    const auto n = static_cast<std::ptrdiff_t>(xs.size());
    std::size_t outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n > parallel_min_particles)
    for (std::ptrdiff_t p = 0; p < n; ++p) {
      const auto i = static_cast<std::size_t>(p);
      outside += one(xs[i], &out.cell[8 * i], &out.weight[8 * i]) ? 1 : 0;
    }
    outside_ += outside;
  }

  [[nodiscard]] std::size_t cell_of(const Vec3& x) const override {
    bool outside = false;
    const std::size_t c = nearest_cell(x, outside);
    if (outside) ++outside_;
    return c;
  }

 private:
  // The fluid cell nearest to x; `outside` is set when x lies beyond the cells.
  [[nodiscard]] std::size_t nearest_cell(const Vec3& x, bool& outside) const {
    std::array<std::int64_t, 3> ijk{};
    const auto s = scaled(x, outside);
    for (int a = 0; a < 3; ++a) ijk[a] = std::clamp(static_cast<std::int64_t>(std::floor(s[a] + 0.5)), std::int64_t{0}, n_[a] - 1);
    const std::size_t c = index(ijk);
    return solid(c) ? nearest_fluid(ijk) : c;
  }

  // Position in units of cells, relative to the first cell centre; `outside` is set beyond the cells.
  [[nodiscard]] std::array<double, 3> scaled(const Vec3& x, bool& outside) const {
    const double p[3] = {x.x, x.y, x.z};
    std::array<double, 3> s{};
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      const double u = (p[a] - b_.origin[ua]) / b_.spacing[ua];
      if (u < 0.0 || u > static_cast<double>(n_[a]) || !std::isfinite(u)) outside = true;
      s[ua] = u - 0.5;
    }
    return s;
  }

  [[nodiscard]] std::size_t index(const std::array<std::int64_t, 3>& ijk) const {
    return static_cast<std::size_t>(ijk[0] + n_[0] * (ijk[1] + n_[1] * ijk[2]));
  }

  // The 8 weights of x (safe to call from several threads); true when x lies beyond the cells.
  bool one(const Vec3& x, std::uint32_t* cell, double* w) const {
    bool outside = false;
    const auto s = scaled(x, outside);
    std::array<std::array<std::int64_t, 2>, 3> idx{};
    std::array<std::array<double, 2>, 3> wt{};
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      const double sa = std::clamp(s[ua], 0.0, static_cast<double>(n_[a] - 1));  // clamp beyond the outer centres
      const auto i0 = std::min(static_cast<std::int64_t>(std::floor(sa)), n_[a] - 1);
      const double f = sa - static_cast<double>(i0);
      idx[ua] = {i0, std::min(i0 + 1, n_[a] - 1)};
      wt[ua] = {1.0 - f, f};
    }
    double total = 0;
    for (int k = 0; k < 8; ++k) {
      const std::array<std::int64_t, 3> ijk{idx[0][k & 1], idx[1][(k >> 1) & 1], idx[2][(k >> 2) & 1]};
      const std::size_t c = index(ijk);
      cell[k] = static_cast<std::uint32_t>(c);
      w[k] = solid(c) ? 0.0 : wt[0][k & 1] * wt[1][(k >> 1) & 1] * wt[2][(k >> 2) & 1];
      total += w[k];
    }
    if (total > 1e-12) {
      for (int k = 0; k < 8; ++k) w[k] /= total;
      return outside;
    }
    // Only solid cells around: everything to the nearest fluid cell.
    std::fill(w, w + 8, 0.0);
    cell[0] = static_cast<std::uint32_t>(nearest_cell(x, outside));
    w[0] = 1.0;
    return outside;
  }

  [[nodiscard]] std::size_t nearest_fluid(const std::array<std::int64_t, 3>& at) const {
    const std::int64_t reach = std::max({n_[0], n_[1], n_[2]});
    for (std::int64_t r = 1; r <= reach; ++r) {
      std::size_t best = cells_;
      std::int64_t best_d2 = 0;
      for (std::int64_t k = std::max<std::int64_t>(0, at[2] - r); k <= std::min(n_[2] - 1, at[2] + r); ++k)
        for (std::int64_t j = std::max<std::int64_t>(0, at[1] - r); j <= std::min(n_[1] - 1, at[1] + r); ++j)
          for (std::int64_t i = std::max<std::int64_t>(0, at[0] - r); i <= std::min(n_[0] - 1, at[0] + r); ++i) {
            const std::size_t c = index({i, j, k});
            const std::int64_t d2 = (i - at[0]) * (i - at[0]) + (j - at[1]) * (j - at[1]) + (k - at[2]) * (k - at[2]);
            if (!solid(c) && (best == cells_ || d2 < best_d2)) best = c, best_d2 = d2;
          }
      if (best != cells_) return best;
    }
    throw std::logic_error("block: no fluid cell");  // excluded by the constructor
  }

  bridge::CartesianBlock b_;
  std::int64_t n_[3]{};
  double volume_ = 0;
  std::size_t cells_ = 0;
};

}  // namespace

std::unique_ptr<CellLocator> make_block_locator(const bridge::CartesianBlock& block) {
  return std::make_unique<BlockLocator>(block);
}

}  // namespace kiln::particles::coupling
