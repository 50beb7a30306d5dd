// Natural convection in the differentially heated square cavity against de Vahl Davis (1983,
// Int. J. Numer. Methods Fluids 3, 249-264: the benchmark solution's mean Nusselt number 1.118, 2.243,
// 4.519 at Ra = 1e3, 1e4, 1e5, Pr = 0.71), with the Boussinesq buoyancy and with the low-Mach ideal gas
// at a small temperature difference (epsilon = dT / (2 T_0) = 0.005, T_0 = 300 K), where the two
// agree. The grids: the error is second order in h (Nu on 32, 48 and 64 cells at Ra = 1e4: 2.2670,
// 2.2545, 2.2501, observed order 2.0, extrapolated 2.2444, 0.06 % above the benchmark); Ra = 1e3 and
// 1e4 are compared directly on 32 and 48 cells, Ra = 1e5 (whose boundary layers are thinner) by its
// Richardson extrapolation from 32 and 48 cells.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "support/heated_cavity.hpp"

namespace kiln::fluid {
namespace {

using testing::heated_cavity_nusselt;

void expect_nusselt(double rayleigh, int n, const char* density, double benchmark) {
  const auto nu = heated_cavity_nusselt(rayleigh, n, density, 0.005);
  fmt::print("Ra {:g} {} {}x{}: Nu hot {:.4f} cold {:.4f}, de Vahl Davis {}: {:+.2f} % ({} steps, p0 ratio {:.8f})\n",
             rayleigh, density, n, n, nu.hot, nu.cold, benchmark, 100.0 * (nu.hot / benchmark - 1.0), nu.steps,
             nu.thermodynamic_pressure_ratio);
  EXPECT_NEAR(nu.hot / benchmark, 1.0, 0.01);
  EXPECT_NEAR(nu.cold / benchmark, 1.0, 0.01);
}

// Second-order Richardson extrapolation from n and 1.5 n cells.
void expect_extrapolated_nusselt(double rayleigh, const char* density, double benchmark) {
  const auto coarse = heated_cavity_nusselt(rayleigh, 32, density, 0.005);
  const auto fine = heated_cavity_nusselt(rayleigh, 48, density, 0.005);
  const double r2 = 1.5 * 1.5;
  const double extrapolated = (r2 * fine.hot - coarse.hot) / (r2 - 1.0);
  fmt::print("Ra {:g} {}: Nu 32x32 {:.4f}, 48x48 {:.4f}, extrapolated {:.4f}, de Vahl Davis {}: {:+.2f} %\n", rayleigh,
             density, coarse.hot, fine.hot, extrapolated, benchmark, 100.0 * (extrapolated / benchmark - 1.0));
  EXPECT_NEAR(extrapolated / benchmark, 1.0, 0.01);
  EXPECT_GT(coarse.hot, fine.hot);  // converging from above, as the extrapolation assumes
  EXPECT_NEAR(fine.cold / fine.hot, 1.0, 1e-3);  // steady: the heat in is the heat out
}

TEST(NaturalConvection, BoussinesqCavityAtRa1e3MatchesDeVahlDavis) { expect_nusselt(1e3, 32, "boussinesq", 1.118); }
TEST(NaturalConvection, IdealGasCavityAtRa1e3MatchesDeVahlDavis) { expect_nusselt(1e3, 32, "ideal_gas", 1.118); }
TEST(NaturalConvection, BoussinesqCavityAtRa1e4MatchesDeVahlDavis) { expect_nusselt(1e4, 48, "boussinesq", 2.243); }
TEST(NaturalConvection, IdealGasCavityAtRa1e4MatchesDeVahlDavis) { expect_nusselt(1e4, 48, "ideal_gas", 2.243); }
TEST(NaturalConvection, BoussinesqCavityAtRa1e5ExtrapolatesToDeVahlDavis) {
  expect_extrapolated_nusselt(1e5, "boussinesq", 4.519);
}
TEST(NaturalConvection, IdealGasCavityAtRa1e5ExtrapolatesToDeVahlDavis) {
  expect_extrapolated_nusselt(1e5, "ideal_gas", 4.519);
}

}  // namespace
}  // namespace kiln::fluid
