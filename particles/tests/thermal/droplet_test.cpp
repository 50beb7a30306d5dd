// A pure water droplet at rest in dry air, started at its wet-bulb temperature, follows the d^2 law
// (Spalding, Some fundamentals of combustion, 1955; Turns, An Introduction to Combustion, eq. 3.58):
//   d^2(t) = d0^2 - K t,   K = 8 D c M_w ln[(p - p_v,gas)/(p - p_sat(T_w))] / rho_l
// so the lifetime is d0^2 / K. At Re = 0 (Nu = Sh = 2) the wet bulb does not depend on d, so the
// temperature stays at T_w while the droplet shrinks.
#include <gtest/gtest.h>

#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/properties/water.hpp"
#include "support/bisect.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"
#include "thermal/thermal_batch.hpp"

namespace kiln::particles {
namespace {

constexpr double Tg = 373.15, p = 101325.0, d0 = 200e-6;

// k (T_g - T_w) = L(T_w) D c M_w ln[p/(p - p_sat(T_w))] at the film temperature (Nu = Sh = 2).
double wet_bulb() {
  auto imbalance = [](double Tw) {
    const double Tf = 0.5 * (Tg + Tw);
    const double cM = p * constants::molar_mass_water / (constants::gas_constant * Tf);
    return air::conductivity(Tf) * (Tg - Tw) -
           water::latent_heat(Tw) * fuller_diffusivity(Tf, p) * cM * std::log(p / (p - water::saturation_pressure(Tw)));
  };
  return testing::bisect(imbalance, 250.0, Tg);
}

TEST(Droplet, LifetimeFollowsTheDSquaredLaw) {
  const double Tw = wet_bulb();
  const double Tf = 0.5 * (Tg + Tw);
  const double cM = p * constants::molar_mass_water / (constants::gas_constant * Tf);
  const double rho_l = water::saturated_liquid_density(293.15);  // the model's droplet density
  const double K = 8 * fuller_diffusivity(Tf, p) * cM * std::log(p / (p - water::saturation_pressure(Tw))) / rho_l;
  const double lifetime = d0 * d0 / K;

  testing::DryingSceneOptions o;
  o.dry_density = 0.0;  // no solids: a droplet
  o.solid_cp = 0.0;
  o.porosity = 0.0;
  o.critical_moisture = 0.0;
  o.drying = "constant_rate";
  o.integrator = "model = \"cvode\"\nrtol = 1e-9";
  ThermalCore core(testing::drying_scene(o));
  core.append({d0, Tw, 0.0});
  const double window = lifetime / 1000;
  double gone_at = -1;
  testing::run_windows(core, testing::dry_air(Tg, 0.0), 1.1 * lifetime, window, [&](double t) {
    if (core.moisture_kg()[0] > 0) {
      const double d = droplet_diameter(core.moisture_kg()[0]);
      EXPECT_NEAR(d * d, d0 * d0 - K * t, 2e-4 * d0 * d0) << "t = " << t;
      EXPECT_NEAR(core.temperature_K()[0], Tw, 1e-3);
    } else if (gone_at < 0) {
      gone_at = t;
    }
  });
  ASSERT_GT(gone_at, 0);
  EXPECT_NEAR(gone_at, lifetime, 1e-3 * lifetime + window);
}

}  // namespace
}  // namespace kiln::particles
