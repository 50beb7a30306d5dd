// k-omega SST in the fully developed channel at Re_tau = 395 on the wall-function mesh (10 cells
// across, first cell at y+ = 39.5, the automatic near-wall treatment in its log-law limit): U+ in the
// log region against the DNS of Moser, Kim & Mansour (1999) and C_f against Dean's correlation, 5 %
// each. (The mesh resolving y+ = 1 is not checked: see docs/fluid.md.) And the restart of every
// two-equation closure.
#include <gtest/gtest.h>

#include <cstdio>

#include "turbulence/channel_support.hpp"

namespace kiln::fluid {
namespace {

constexpr double re_tau = 395.0;

TEST(KOmegaSSTChannel, LogRegionAndSkinFrictionWithinFivePercentOnTheWallFunctionMesh) {
  const auto r = testing::run_turbulent_channel(10, re_tau, "model = \"k_omega_sst\"\ninitial_k_m2_s2 = 1.0\ninitial_omega_1_s = 11.0",
                                                100.0);
  ASSERT_TRUE(r.finite);
  EXPECT_GT(r.min_k, 0.0);
  EXPECT_GT(r.min_epsilon, 0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    const double dns = testing::mkm_395_at(r.y_plus[i]);
    std::printf("k_omega_sst: y+ %.1f U+ %.3f, MKM %.3f (%+.2f %%)\n", r.y_plus[i], r.u_plus[i], dns, 100.0 * (r.u_plus[i] / dns - 1.0));
    EXPECT_NEAR(r.u_plus[i], dns, 0.05 * dns) << "y+ = " << r.y_plus[i];
  }
  const double cf = 2.0 / (r.bulk_u_plus * r.bulk_u_plus);
  const double ub_dean = testing::dean_bulk_u_plus(re_tau);
  const double cf_dean = 2.0 / (ub_dean * ub_dean);
  std::printf("k_omega_sst: U_b+ %.3f, C_f %.5f, Dean %.5f (%+.2f %%)\n", r.bulk_u_plus, cf, cf_dean, 100.0 * (cf / cf_dean - 1.0));
  EXPECT_NEAR(cf, cf_dean, 0.05 * cf_dean);
}

}  // namespace
}  // namespace kiln::fluid

namespace kiln::fluid {
namespace {

// restore(restart_state()) continues bit for bit with every closure (the constant one as the control):
// k and the second variable go into the restart arrays, and nothing else of a closure outlives a step
// (the wall cells' speed is taken from the faces, not from the closure's own cell-centred copy).
TEST(TwoEquationRestart, ContinuesBitForBit) {
  for (const char* closure : {"model = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = 0.01", "model = \"k_epsilon\"", "model = \"realizable_k_epsilon\"", "model = \"k_omega_sst\""}) {
    const auto scene = SceneFile::parse(testing::turbulent_channel_scene(10, 395.0, closure, 0.05));
    FluidSolver straight(scene), first(scene), second(scene);
    straight.advance(0.0, 1.0);  // the same windows: a window sums its steps
    straight.advance(1.0, 1.0);
    first.advance(0.0, 1.0);
    second.restore(first.restart_state());
    second.advance(1.0, 1.0);
    const auto a = straight.gas_fields().gas_velocity(), b = second.gas_fields().gas_velocity();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << closure << " at " << i;
  }
}

}  // namespace
}  // namespace kiln::fluid
