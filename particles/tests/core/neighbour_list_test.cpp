// The neighbour list (core/neighbour_list.hpp) against the oracle of every pair tested directly:
// a long thin line of particles (a pneumatic pipe) with one particle far away, the case that caps
// the cell grid. The list must hold exactly the pairs closer than r_i + r_j + skin, each once.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "core/neighbour_list.hpp"

namespace kiln::particles::dem {
namespace {

ParticleArrays line_of_particles(std::size_t n, double length_m, double bore_m, double radius_m) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> along(0.0, length_m), across(-0.5 * bore_m, 0.5 * bore_m);
  ParticleArrays p;
  for (std::size_t i = 0; i < n; ++i)
    p.append({along(rng), across(rng), across(rng)}, {}, {}, radius_m, 1e-5, 293.15, static_cast<std::int64_t>(i),
             static_cast<std::int32_t>(i));
  p.append({length_m + 50.0, 0.0, 0.0}, {}, {}, radius_m, 1e-5, 293.15, static_cast<std::int64_t>(n),
           static_cast<std::int32_t>(n));  // one that flew far away
  return p;
}

std::set<std::pair<std::int64_t, std::int64_t>> pairs_by_direct_test(const ParticleArrays& p, double skin) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double cut = p.radius[i] + p.radius[j] + skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut) out.insert(std::minmax(p.id[i], p.id[j]));
    }
  return out;
}

TEST(NeighbourList, ALongLineHoldsExactlyThePairsWithinReachAndIsCoarsenedAlongItsLength) {
  const double r = 1.5e-3, skin = 1.5e-3, min_cell = 2 * r + skin;
  ParticleArrays p = line_of_particles(6000, 2.0, 0.08, r);
  const auto expected = pairs_by_direct_test(p, skin);
  ASSERT_GT(expected.size(), 100u);  // the test must see pairs

  CellGrid grid;
  p.permute(grid.sort(p, Domain{}, min_cell));
  PairList list;
  grid.build_pairs(p, Domain{}, skin, list);

  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t s = 0; s < list.owners(); ++s)
    for (auto k = list.offset[s]; k < list.offset[s + 1]; ++k)
      EXPECT_TRUE(listed.insert(std::minmax(p.id[s], p.id[static_cast<std::size_t>(list.partner[static_cast<std::size_t>(k)])])).second)
          << "a pair listed twice";
  EXPECT_EQ(listed, expected);

  // The far particle makes the grid exceed its cap; it is coarsened along the long direction only:
  // across the bore it still has cells of about min_cell (the 27 cells searched stay small).
  const auto& n = grid.counts();
  EXPECT_LE(static_cast<double>(n[0]) * n[1] * n[2], cells_per_particle_cap * static_cast<double>(p.size()));
  EXPECT_GT(static_cast<double>(n[0]) * n[1] * n[2], 0.5 * cells_per_particle_cap * static_cast<double>(p.size()));
  EXPECT_EQ(n[1], static_cast<int>(0.08 / min_cell) + 1);
  EXPECT_EQ(n[2], static_cast<int>(0.08 / min_cell) + 1);
  EXPECT_GT(n[0], n[1]);
}

}  // namespace
}  // namespace kiln::particles::dem
