// Kernel weights on a cloud of cell centroids, found through a uniform hash grid (cell_locator.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "coupling/locators.hpp"

namespace kiln::particles::coupling {

namespace {

class CloudLocator final : public CellLocator {
 public:
  CloudLocator(const bridge::CellCloud& c, const LocatorSettings& s) : volumes_(c.volumes), settings_(s) {
    const std::size_t n = volumes_.size();
    if (n == 0 || c.centroids.size() != 3 * n) throw std::invalid_argument("cloud: needs 3 coordinates per cell volume");
    centroids_.resize(n);
    double mean_volume = 0;
    for (std::size_t i = 0; i < n; ++i) {
      centroids_[i] = {c.centroids[3 * i], c.centroids[3 * i + 1], c.centroids[3 * i + 2]};
      mean_volume += volumes_[i] / static_cast<double>(n);
    }
    bin_ = std::cbrt(mean_volume);
    for (std::size_t i = 0; i < n; ++i) grid_[key(bin_of(centroids_[i]))].push_back(static_cast<std::uint32_t>(i));
    for (const auto& [k, v] : grid_) {
      const Bin b = unkey(k);
      for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], b[a]), hi_[a] = std::max(hi_[a], b[a]);
    }
  }

  [[nodiscard]] std::size_t cells() const noexcept override { return volumes_.size(); }
  [[nodiscard]] double volume(std::size_t c) const override { return volumes_[c]; }
  [[nodiscard]] bool solid(std::size_t) const override { return false; }
  [[nodiscard]] std::size_t stride() const noexcept override { return settings_.cloud_neighbours; }

  [[nodiscard]] std::size_t cell_of(const Vec3& x) const override {
    const Bin at = bin_of(x);
    std::size_t best = cells();
    double best_d2 = std::numeric_limits<double>::infinity();
    // Rings of bins until the best candidate is closer than anything the next ring could hold.
    const std::int64_t reach = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2]}) + 2 +
                               std::max({std::abs(at[0] - lo_[0]), std::abs(at[1] - lo_[1]), std::abs(at[2] - lo_[2])});
    for (std::int64_t r = 0; r <= reach; ++r) {
      visit_ring(at, r, [&](std::uint32_t c) {
        const double d2 = dist2(x, centroids_[c]);
        if (d2 < best_d2 || (d2 == best_d2 && c < best)) best = c, best_d2 = d2;
      });
      if (best < cells() && std::sqrt(best_d2) <= static_cast<double>(r) * bin_) break;
    }
    return best;
  }

  void weights(std::span<const Vec3> xs, WeightTable& out) const override {
    const std::size_t S = stride();
    out.resize(xs.size(), S);
    std::vector<std::pair<double, std::uint32_t>> found;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Vec3& x = xs[i];
      const std::size_t nearest = cell_of(x);
      const double R = settings_.kernel_width * std::cbrt(volumes_[nearest]);
      found.clear();
      const auto reach = static_cast<std::int64_t>(std::ceil(R / bin_)) + 1;  // ring r holds points >= (r-1) bins away
      const Bin at = bin_of(x);
      for (std::int64_t r = 0; r <= reach; ++r)
        visit_ring(at, r, [&](std::uint32_t c) {
          const double q2 = dist2(x, centroids_[c]) / (R * R);
          if (q2 < 1.0) found.emplace_back((1.0 - q2) * (1.0 - q2) * volumes_[c], c);
        });
      if (found.size() > S) {
        std::ranges::nth_element(found, found.begin() + static_cast<std::ptrdiff_t>(S - 1), std::greater<>{});
        found.resize(S);
      }
      double total = 0;
      for (const auto& f : found) total += f.first;
      if (found.empty() || !(total > 0)) {
        out.cell[i * S] = static_cast<std::uint32_t>(nearest);
        out.weight[i * S] = 1.0;
        continue;
      }
      for (std::size_t k = 0; k < found.size(); ++k) {
        out.cell[i * S + k] = found[k].second;
        out.weight[i * S + k] = found[k].first / total;
      }
    }
  }

 private:
  using Bin = std::array<std::int64_t, 3>;
  static double dist2(const Vec3& a, const Vec3& b) {
    const Vec3 d = a - b;
    return dot(d, d);
  }
  [[nodiscard]] Bin bin_of(const Vec3& x) const {
    auto f = [&](double v) { return static_cast<std::int64_t>(std::floor(std::clamp(v / bin_, -1e15, 1e15))); };
    return {f(x.x), f(x.y), f(x.z)};
  }
  static std::uint64_t key(const Bin& b) {
    auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1LL << 20)) & 0x1FFFFF; };
    return u(b[0]) | (u(b[1]) << 21) | (u(b[2]) << 42);
  }
  static Bin unkey(std::uint64_t k) {
    auto s = [](std::uint64_t v) { return static_cast<std::int64_t>(v & 0x1FFFFF) - (1LL << 20); };
    return {s(k), s(k >> 21), s(k >> 42)};
  }
  // Calls f(cell) for every centroid in the bins at Chebyshev distance exactly r from `at`, clipped to
  // the occupied bin range.
  template <class F>
  void visit_ring(const Bin& at, std::int64_t r, F&& f) const {
    for (std::int64_t k = std::max(at[2] - r, lo_[2]); k <= std::min(at[2] + r, hi_[2]); ++k)
      for (std::int64_t j = std::max(at[1] - r, lo_[1]); j <= std::min(at[1] + r, hi_[1]); ++j) {
        const bool face = std::abs(k - at[2]) == r || std::abs(j - at[1]) == r;
        for (std::int64_t i = std::max(at[0] - r, lo_[0]); i <= std::min(at[0] + r, hi_[0]); ++i) {
          if (!face && std::abs(i - at[0]) != r) continue;
          const auto it = grid_.find(key({i, j, k}));
          if (it == grid_.end()) continue;
          for (std::uint32_t c : it->second) f(c);
        }
      }
  }

  std::vector<Vec3> centroids_;
  std::vector<double> volumes_;
  LocatorSettings settings_;
  double bin_ = 1;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;
  Bin lo_{std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
          std::numeric_limits<std::int64_t>::max()};
  Bin hi_{std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
          std::numeric_limits<std::int64_t>::min()};
};

}  // namespace

std::unique_ptr<CellLocator> make_cloud_locator(const bridge::CellCloud& cloud, const LocatorSettings& settings) {
  return std::make_unique<CloudLocator>(cloud, settings);
}

std::unique_ptr<CellLocator> make_locator(const bridge::CellLayout& cells, LocatorSettings settings) {
  if (const auto* b = std::get_if<bridge::CartesianBlock>(&cells)) return make_block_locator(*b);
  return make_cloud_locator(std::get<bridge::CellCloud>(cells), settings);
}

}  // namespace kiln::particles::coupling
