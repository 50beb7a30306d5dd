// Lid-driven cavity against Ghia, Ghia & Shin (1982), J. Comput. Phys. 48, 387, Table I
// (equations/ghia_1982_table1.txt): u on the vertical centreline at the 15 interior points.
#include <gtest/gtest.h>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

double max_error_vs_ghia(int n, int re, double courant) {
  const auto rows = testing::ghia_table();
  EXPECT_EQ(rows.size(), 17u);
  FluidSolver s(SceneFile::parse(testing::cavity_scene(n, re, courant)));
  testing::run_to_steady(s, 1.0, 1e-5, 200.0);
  std::vector<double> ys;
  for (const auto& r : rows)
    if (r.y > 0.0 && r.y < 1.0) ys.push_back(r.y);
  const auto u = testing::centreline_u(s, ys);
  double worst = 0.0;
  std::size_t i = 0;
  for (const auto& r : rows) {
    if (!(r.y > 0.0 && r.y < 1.0)) continue;
    const double ref = re == 100 ? r.re100 : r.re400;
    worst = std::max(worst, std::abs(u[i++] - ref));
  }
  return worst;
}

}  // namespace

double cavity_error(int n, int re) { return max_error_vs_ghia(n, re, 2.0); }

namespace {

// Coarse variants, always run: 64 x 64 within 3 % of the lid speed.
TEST(LidDrivenCavity, Re100On64x64MatchesGhiaWithin3Percent) { EXPECT_LT(max_error_vs_ghia(64, 100, 2.0), 0.03); }
TEST(LidDrivenCavity, Re400On64x64MatchesGhiaWithin3Percent) { EXPECT_LT(max_error_vs_ghia(64, 400, 2.0), 0.03); }

}  // namespace
}  // namespace kiln::fluid
