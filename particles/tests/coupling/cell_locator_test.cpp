// Particle-to-cell weights: total volume conserved exactly, smooth across cell faces, linear gas
// fields interpolated exactly, solid cells get nothing; the cloud locator finds nearest centroids.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "coupling/cell_locator.hpp"
#include "coupling/window_coupling.hpp"

namespace kiln::particles::coupling {
namespace {

constexpr double pi = 3.14159265358979323846;

bridge::CartesianBlock block() {  // 6 x 5 x 4 cells of 2 mm x 3 mm x 4 mm from (-1, 0, 2) cm
  return bridge::make_block({-0.01, 0.0, 0.02}, {2e-3, 3e-3, 4e-3}, {6, 5, 4});
}

std::vector<Vec3> random_points(std::size_t n, Vec3 lo, Vec3 hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = {lo.x + u(rng) * (hi.x - lo.x), lo.y + u(rng) * (hi.y - lo.y), lo.z + u(rng) * (hi.z - lo.z)};
  return x;
}

double row_sum(const WeightTable& w, std::size_t i) {
  return std::accumulate(w.weight.begin() + static_cast<std::ptrdiff_t>(i * w.stride),
                         w.weight.begin() + static_cast<std::ptrdiff_t>((i + 1) * w.stride), 0.0);
}

TEST(BlockLocator, TotalMappedVolumeEqualsParticleVolume) {
  auto b = block();
  b.solid[7] = b.solid[8] = b.solid[40] = 1;
  const auto loc = make_locator(b);
  // Inside, near walls, beside solid cells and a few outside the block (clamped onto it).
  const auto x = random_points(2000, {-0.0105, -0.001, 0.019}, {0.0025, 0.0155, 0.0365}, 3);
  std::vector<double> d(x.size());
  std::mt19937_64 rng(5);
  for (auto& di : d) di = std::uniform_real_distribution<double>(0.5e-3, 2e-3)(rng);
  const auto phi = solid_fraction(*loc, x, d);
  double mapped = 0, particles = 0;
  for (std::size_t c = 0; c < phi.size(); ++c) mapped += phi[c] * loc->volume(c);
  for (double di : d) particles += pi / 6 * di * di * di;
  EXPECT_NEAR(mapped / particles, 1.0, 1e-13);
  EXPECT_GT(loc->outside_count(), 0u);
  for (std::size_t c : {7u, 8u, 40u}) EXPECT_EQ(phi[c], 0.0) << "solid cell " << c << " received volume";
  WeightTable w;
  loc->weights(x, w);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(row_sum(w, i), 1.0, 1e-14);
    for (std::size_t k = 0; k < w.stride; ++k) EXPECT_GE(w.weight[i * w.stride + k], 0.0);
  }
}

TEST(BlockLocator, WeightsChangeContinuouslyAcrossACellFace) {
  const auto b = block();
  const auto loc = make_locator(b);
  // A particle (1/3 to 2/3 of a cell across) moving in x through the face between cells 2 and 3.
  const double face = -0.01 + 3 * 2e-3;
  const double d = 0.5 * 2e-3;
  std::vector<double> before;
  double worst_jump = 0;
  const int steps = 2000;
  for (int s = 0; s <= steps; ++s) {
    const double xpos = face - 1.5e-3 + 3e-3 * s / steps;
    const std::vector<Vec3> x{{xpos, 7e-3, 0.029}};
    const auto phi = solid_fraction(*loc, x, std::vector<double>{d});
    if (!before.empty())
      for (std::size_t c = 0; c < phi.size(); ++c) worst_jump = std::max(worst_jump, std::abs(phi[c] - before[c]));
    before = phi;
  }
  // Trilinear weights move by (step / spacing) per step: 1.5e-6 m / 2e-3 m of the particle's fraction.
  const double particle_fraction = pi / 6 * d * d * d / (2e-3 * 3e-3 * 4e-3);
  EXPECT_LT(worst_jump, 1.01 * particle_fraction * (3e-3 / steps) / 2e-3);
  EXPECT_GT(worst_jump, 0.0);
}

TEST(BlockLocator, LinearGasFieldIsInterpolatedExactly) {
  const auto b = block();
  const auto loc = make_locator(b);
  auto field_at = [](const Vec3& p) { return 300.0 + 2e3 * p.x - 5e3 * p.y + 7e2 * p.z; };
  std::vector<double> T(loc->cells());
  for (std::size_t k = 0, c = 0; k < 4; ++k)
    for (std::size_t j = 0; j < 5; ++j)
      for (std::size_t i = 0; i < 6; ++i, ++c)
        T[c] = field_at({-0.01 + (i + 0.5) * 2e-3, (j + 0.5) * 3e-3, 0.02 + (k + 0.5) * 4e-3});
  // Between the outermost cell centres.
  const auto x = random_points(500, {-0.009, 1.5e-3, 0.022}, {0.001, 13.5e-3, 0.034}, 11);
  WeightTable w;
  loc->weights(x, w);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(w.interpolate(i, T), field_at(x[i]), 1e-11);
}

TEST(BlockLocator, SolidCellsGetNothingAndAParticleInsideOneGoesToTheNearestFluidCell) {
  auto b = bridge::make_block({0, 0, 0}, {1, 1, 1}, {3, 3, 1});
  for (std::size_t c = 0; c < 9; ++c) b.solid[c] = c != 5;  // only cell (2, 1) is fluid
  const auto loc = make_locator(b);
  const std::vector<Vec3> x{{0.5, 0.5, 0.5}, {1.5, 1.5, 0.5}, {2.9, 1.2, 0.5}};
  WeightTable w;
  loc->weights(x, w);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(row_sum(w, i), 1.0, 1e-15);
    for (std::size_t k = 0; k < w.stride; ++k)
      if (w.weight[i * w.stride + k] > 0) {
        EXPECT_EQ(w.cell[i * w.stride + k], 5u) << i;
      }
  }
  EXPECT_EQ(loc->cell_of({0.1, 0.1, 0.5}), 5u);
}

bridge::CellCloud cloud_of(const bridge::CartesianBlock& b) {  // the block's cells as a cloud
  bridge::CellCloud c;
  for (std::uint64_t k = 0; k < b.counts[2]; ++k)
    for (std::uint64_t j = 0; j < b.counts[1]; ++j)
      for (std::uint64_t i = 0; i < b.counts[0]; ++i) {
        c.centroids.push_back(b.origin[0] + (static_cast<double>(i) + 0.5) * b.spacing[0]);
        c.centroids.push_back(b.origin[1] + (static_cast<double>(j) + 0.5) * b.spacing[1]);
        c.centroids.push_back(b.origin[2] + (static_cast<double>(k) + 0.5) * b.spacing[2]);
        c.volumes.push_back(b.spacing[0] * b.spacing[1] * b.spacing[2]);
      }
  return c;
}

TEST(CloudLocator, NearestCentroidMatchesABruteForceSearch) {
  // Irregular cloud: jittered centroids with varied volumes.
  bridge::CellCloud c;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 8; ++i) {
        c.centroids.insert(c.centroids.end(), {i + u(rng), j + u(rng), k + u(rng)});
        c.volumes.push_back(1.0 + u(rng));
      }
  const auto loc = make_locator(c);
  for (const auto& p : random_points(400, {-2, -2, -2}, {10, 9, 8}, 19)) {
    std::size_t best = 0;
    double best_d2 = 1e300;
    for (std::size_t i = 0; i < c.volumes.size(); ++i) {
      const double dx = p.x - c.centroids[3 * i], dy = p.y - c.centroids[3 * i + 1], dz = p.z - c.centroids[3 * i + 2];
      if (dx * dx + dy * dy + dz * dz < best_d2) best = i, best_d2 = dx * dx + dy * dy + dz * dz;
    }
    EXPECT_EQ(loc->cell_of(p), best);
  }
}

TEST(CloudLocator, KernelWeightsConserveVolumeAndAreSmooth) {
  const auto loc = make_locator(cloud_of(block()));
  const auto x = random_points(1000, {-0.01, 0.0, 0.02}, {0.002, 0.015, 0.036}, 23);
  const std::vector<double> d(x.size(), 1e-3);
  const auto phi = solid_fraction(*loc, x, d);
  double mapped = 0;
  for (std::size_t c = 0; c < phi.size(); ++c) mapped += phi[c] * loc->volume(c);
  EXPECT_NEAR(mapped / (x.size() * pi / 6 * 1e-9), 1.0, 1e-13);
  // Moving a particle by 1 um changes no cell's weight by more than a few 1e-3 (a kernel of 1.5 cells).
  double worst = 0;
  std::vector<double> prev;
  for (int s = 0; s <= 3000; ++s) {
    const std::vector<Vec3> p{{-0.006 + 1e-6 * s, 7.2e-3, 0.029}};
    WeightTable w;
    loc->weights(p, w);
    std::vector<double> dense(loc->cells(), 0.0);
    w.deposit(0, 1.0, dense);
    if (!prev.empty())
      for (std::size_t c = 0; c < dense.size(); ++c) worst = std::max(worst, std::abs(dense[c] - prev[c]));
    prev = dense;
  }
  EXPECT_LT(worst, 5e-3);
}

}  // namespace
}  // namespace kiln::particles::coupling
