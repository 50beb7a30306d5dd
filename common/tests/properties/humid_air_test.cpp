#include <gtest/gtest.h>

#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/properties/water.hpp"

namespace {

TEST(HumidAir, MassFractionAndPartialPressureAreInverse) {
  for (double pv : {0.0, 100.0, 5000.0, 50000.0}) {
    const double Y = kiln::humid_air::vapour_mass_fraction(101325.0, pv);
    EXPECT_NEAR(kiln::humid_air::vapour_partial_pressure(101325.0, Y), pv, 1e-9 * 101325.0);
  }
}

TEST(HumidAir, SaturatedAirAt20CMatchesAshraeIdealMixture) {
  // ASHRAE Handbook Fundamentals (2017) ch. 1: p_ws(20 C) = 2.3392 kPa (Table 3) and the ideal
  // mixture humidity ratio W_s = 0.621945 p_ws / (p - p_ws) (eq. 23), mass fraction W/(1+W).
  const double W = 0.621945 * 2339.2 / (101325.0 - 2339.2);
  const double Y = kiln::humid_air::vapour_mass_fraction_at(293.15, 101325.0, 1.0);
  EXPECT_NEAR(Y, W / (1.0 + W), 2e-4 * Y);
}

TEST(HumidAir, DryAirDensityAt0C) {
  // Ideal-gas dry air at 273.15 K and 1 atm: 1.2922 kg/m^3 (Lemmon et al. 2000 gives 1.2931 real gas).
  EXPECT_NEAR(kiln::humid_air::density(273.15, 101325.0, 0.0), 1.2931, 0.002);
}

TEST(VapourDiffusivity, FullerMatchesMeasuredValueAt298K) {
  // Marrero & Mason, J. Phys. Chem. Ref. Data 1 (1972) 3: D(H2O-air, 298 K, 1 atm) = 2.6e-5 m^2/s.
  EXPECT_NEAR(kiln::fuller_diffusivity(298.15, 101325.0), 2.6e-5, 0.06 * 2.6e-5);
}

TEST(VapourDiffusivity, SeedFormulaIsEvaluatedAsPrinted) {
  // zhou-2025-coke-silo-cfd-dem.txt: D = 4.56e-9 T^1.5 at 413 K = 3.827e-5 m^2/s.
  EXPECT_NEAR(kiln::zhou_2025_diffusivity(413.0, 101325.0), 4.56e-9 * 8393.18, 1e-8);
  EXPECT_THROW((void)kiln::vapour_diffusivity_law("fuler"), std::invalid_argument);
}

}  // namespace
