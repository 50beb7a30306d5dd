// The constant-rate plateau sits at the wet-bulb temperature: the model's own (the temperature at
// which convective heat exactly supplies the latent heat of the film-limited evaporation, found
// here by bisection) to 0.02 K, and the psychrometric wet bulb of ASHRAE to 2 K.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/correlations/heat_transfer.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/properties/water.hpp"
#include "support/bisect.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles {
namespace {

constexpr double p = 101325.0, d = 3e-3;

// Steady balance of a wet sphere in dry air: h A (T_g - T_w) = L(T_w) W(T_w), with the model's
// stated conventions (Ranz-Marshall Nu and Sh, properties at the film temperature, Stefan film).
double model_wet_bulb(double Tg, double slip) {
  auto imbalance = [&](double Tw) {
    const double Tf = 0.5 * (Tg + Tw);
    const double rho = humid_air::density(Tf, p, 0.0), mu = air::viscosity(Tf), k = air::conductivity(Tf);
    const double D = fuller_diffusivity(Tf, p);
    const double re = rho * slip * d / mu;
    const double nu = heat_transfer::ranz_marshall_number(re, humid_air::heat_capacity(Tf, 0.0) * mu / k);
    const double sh = heat_transfer::ranz_marshall_number(re, mu / (rho * D));
    const double W = evaporation::film_conductance(d, sh, D, p, Tf) * std::log(p / (p - water::saturation_pressure(Tw)));
    return constants::pi * d * k * nu * (Tg - Tw) - water::latent_heat(Tw) * W;
  };
  return testing::bisect(imbalance, 250.0, Tg);
}

// ASHRAE Handbook Fundamentals (2017) ch. 1 eq. 33 (SI) with W = 0 (dry air), solved for t*:
//   0 = (2501 - 2.326 t*) W_s* - 1.006 (t - t*),  W_s* = 0.621945 p_ws(t*) / (p - p_ws(t*))
double ashrae_wet_bulb(double Tg) {
  const double t = Tg - 273.15;
  auto residual = [t](double ts) {
    const double pws = water::saturation_pressure(ts + 273.15);
    const double Ws = 0.621945 * pws / (p - pws);
    return (2501 - 2.326 * ts) * Ws - 1.006 * (t - ts);
  };
  return testing::bisect(residual, -20.0, std::min(t, 99.0)) + 273.15;  // below boiling at 1 atm
}

double plateau_temperature(double Tg, double slip) {
  testing::DryingSceneOptions o;
  o.drying = "constant_rate";
  o.critical_moisture = 0.0;
  ThermalCore core(testing::drying_scene(o));
  core.append({d, 293.15, 0.4});
  const double m0 = core.moisture_kg()[0];
  double plateau = 0;
  // Sample once 60 % of the water is gone: pre-heating is long over (the evaporation term relaxes
  // T towards the wet bulb several times faster than h A / C) and the surface is still wet.
  testing::run_windows(core, testing::dry_air(Tg, slip), 600.0, 0.5, [&](double) {
    if (plateau == 0 && core.moisture_kg()[0] < 0.4 * m0) plateau = core.temperature_K()[0];
  });
  EXPECT_GT(plateau, 0) << "the particle never reached 40 % of its moisture";
  return plateau;
}

class WetBulb : public ::testing::TestWithParam<double> {};

TEST_P(WetBulb, PlateauAtTheModelsOwnWetBulb) {
  const double Tg = GetParam();
  EXPECT_NEAR(plateau_temperature(Tg, 1.0), model_wet_bulb(Tg, 1.0), 0.02);
}

TEST_P(WetBulb, WithinTwoKelvinOfThePsychrometricWetBulb) {
  const double Tg = GetParam();
  EXPECT_NEAR(plateau_temperature(Tg, 1.0), ashrae_wet_bulb(Tg), 2.0);
}

INSTANTIATE_TEST_SUITE_P(DryAir, WetBulb, ::testing::Values(333.15, 413.15));

}  // namespace
}  // namespace kiln::particles
