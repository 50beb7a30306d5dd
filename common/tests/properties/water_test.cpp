// Water saturation properties against IAPWS-95 (python3-iapws, reference_tables.inc).
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/properties/water.hpp"
#include "properties/reference_tables.inc"

namespace {

TEST(Water, SaturationPressureWithinPointOnePercentOfIapws95) {
  for (const auto& row : iapws95_saturation) {
    const double p = kiln::water::saturation_pressure(row.T_K);
    EXPECT_NEAR(p / row.p_sat_Pa, 1.0, 1e-3) << "T = " << row.T_K << " K";
  }
}

TEST(Water, LatentHeatWithinHalfPercentOfIapws95) {
  for (const auto& row : iapws95_saturation) {
    const double L = kiln::water::latent_heat(row.T_K);
    EXPECT_NEAR(L / row.latent_J_per_kg, 1.0, 5e-3) << "T = " << row.T_K << " K";
  }
}

TEST(Water, SaturatedLiquidDensityMatchesIapws95) {
  for (const auto& row : iapws95_saturation)
    EXPECT_NEAR(kiln::water::saturated_liquid_density(row.T_K) / row.rho_liquid, 1.0, 1e-4) << row.T_K;
}

TEST(Water, SlopeIsTheDerivativeOfPressure) {
  for (double T : {280.0, 330.0, 390.0, 450.0, 600.0}) {
    const double h = 1e-5 * T;
    const double fd = (kiln::water::saturation_pressure(T + h) - kiln::water::saturation_pressure(T - h)) / (2 * h);
    EXPECT_NEAR(kiln::water::saturation_pressure_slope(T) / fd, 1.0, 1e-7) << T;
  }
}

TEST(Water, TabulatedLatentHeatMatchesTheFormula) {
  for (double T = 200.0; T < 660.0; T += 0.0731)  // the table ends at 620 K, the formula goes on
    EXPECT_NEAR(kiln::water::latent_heat_tabulated(T), kiln::water::latent_heat(T), 1e-9 * kiln::water::latent_heat(T))
        << T;
}

TEST(Water, SaturationTemperatureInvertsPressure) {
  EXPECT_NEAR(kiln::water::saturation_temperature(101417.9967), 373.15, 1e-6);  // IAPWS-95 normal boiling
  for (double T : {275.0, 320.0, 400.0, 500.0})
    EXPECT_NEAR(kiln::water::saturation_temperature(kiln::water::saturation_pressure(T)), T, 1e-8);
}

}  // namespace
