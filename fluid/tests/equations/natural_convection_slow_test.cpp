// The Ra = 1e5 cavity of de Vahl Davis (1983) on three grids (label slow: the 64 x 64 run takes
// minutes on a shared machine): the observed order of the mean Nusselt number's grid error, and the
// Richardson extrapolation from the two finest grids with that order, against the benchmark 4.519.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "support/heated_cavity.hpp"

namespace kiln::fluid {
namespace {

TEST(NaturalConvectionSlow, BoussinesqCavityAtRa1e5ConvergesAtSecondOrderToDeVahlDavis) {
  const double benchmark = 4.519;
  double nu[3];
  const int n[3] = {32, 48, 64};
  for (int g = 0; g < 3; ++g) nu[g] = testing::heated_cavity_nusselt(1e5, n[g], "boussinesq", 0.005).hot;
  // e(h) = C h^p on grids in the ratios 32 : 48 : 64: solve (nu0 - nu1)/(nu1 - nu2) for p by bisection
  const double ratio = (nu[0] - nu[1]) / (nu[1] - nu[2]);
  const auto model = [&](double p) {
    return (std::pow(32.0, -p) - std::pow(48.0, -p)) / (std::pow(48.0, -p) - std::pow(64.0, -p));
  };
  double lo = 0.5, hi = 4.0;
  for (int it = 0; it < 60; ++it) (model(0.5 * (lo + hi)) < ratio ? lo : hi) = 0.5 * (lo + hi);
  const double p = 0.5 * (lo + hi);
  const double r = std::pow(64.0 / 48.0, p);
  const double extrapolated = (r * nu[2] - nu[1]) / (r - 1.0);
  fmt::print("Ra 1e5 Boussinesq: Nu {:.4f} {:.4f} {:.4f} on 32, 48, 64 cells; observed order {:.2f}; extrapolated "
             "{:.4f}, de Vahl Davis {}: {:+.2f} %; 64 x 64 {:+.2f} %\n",
             nu[0], nu[1], nu[2], p, extrapolated, benchmark, 100.0 * (extrapolated / benchmark - 1.0),
             100.0 * (nu[2] / benchmark - 1.0));
  EXPECT_GT(p, 1.5);
  EXPECT_LT(p, 3.0);
  EXPECT_NEAR(extrapolated / benchmark, 1.0, 0.005);
  EXPECT_NEAR(nu[2] / benchmark, 1.0, 0.02);
}

}  // namespace
}  // namespace kiln::fluid
