// Isothermal receding core against the shrinking-core closed form. With the crust present from the
// start (X = conversion = 1 - m/m_crit), quasi-steady diffusion through film and crust in series gives
// (Levenspiel, Chemical Reaction Engineering, 3rd ed., eqs. 25.23 and 25.24 added in series):
//   t(X) = tau_f X + tau_c [1 - 3 (1 - X)^(2/3) + 2 (1 - X)]
//   tau_f = m_crit / (G_f dPhi),   tau_c = m_crit / (4 pi D_eff c M_w d dPhi)
// with dPhi = ln[(p - p_v,gas) / (p - p_sat(T))] fixed by the constant temperature.
#include <gtest/gtest.h>

#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/correlations/heat_transfer.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/properties/water.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles {
namespace {

constexpr double T = 340.0, p = 101325.0, d = 3e-3, slip = 2.0;
constexpr double porosity = 0.5, X_crit = 0.2, dry_density = 1200.0;

struct ShrinkingCore {
  double tau_film, tau_crust;
  double time_at(double X) const { return tau_film * X + tau_crust * (1 - 3 * std::cbrt((1 - X) * (1 - X)) + 2 * (1 - X)); }
};

ShrinkingCore closed_form(double crust_factor) {
  const double mu = air::viscosity(T), rho = humid_air::density(T, p, 0.0), D = fuller_diffusivity(T, p);
  const double sh = heat_transfer::ranz_marshall_number(rho * slip * d / mu, mu / (rho * D));
  const double G_f = evaporation::film_conductance(d, sh, D, p, T);
  const double dPhi = std::log(p / (p - water::saturation_pressure(T)));
  const double m_crit = X_crit * dry_density * constants::pi / 6 * d * d * d;
  const double cM = p * constants::molar_mass_water / (constants::gas_constant * T);
  return {m_crit / (G_f * dPhi), m_crit / (4 * constants::pi * crust_factor * D * cM * d * dPhi)};
}

// A particle that cannot change temperature (huge solid heat capacity) in gas at the same temperature.
ThermalCore isothermal_core(double crust_porosity, double tortuosity) {
  testing::DryingSceneOptions o;
  o.solid_cp = 1e12;
  o.porosity = porosity;
  o.critical_moisture = X_crit;
  o.crust_porosity = crust_porosity;
  o.crust_tortuosity = tortuosity;
  o.integrator = "model = \"cvode\"\nrtol = 1e-9";
  ThermalCore core(testing::drying_scene(o));
  core.append({d, T, X_crit});  // the crust starts to grow at once
  return core;
}

void expect_follows(ThermalCore core, const ShrinkingCore& oracle, double tolerance_s) {
  const double m_crit = core.moisture_kg()[0];
  const double window = oracle.time_at(1.0) / 400;
  double dry_at = -1;
  testing::run_windows(core, testing::dry_air(T, slip), 1.2 * oracle.time_at(1.0), window, [&](double t) {
    const double X = 1 - core.moisture_kg()[0] / m_crit;
    if (X > 0.05 && X < 0.95) {
      EXPECT_NEAR(t, oracle.time_at(X), tolerance_s) << "X = " << X;
    }
    if (dry_at < 0 && core.moisture_kg()[0] == 0.0) dry_at = t;
  });
  EXPECT_NEAR(core.temperature_K()[0], T, 1e-3);
  ASSERT_GT(dry_at, 0) << "never dried";
  EXPECT_NEAR(dry_at, oracle.time_at(1.0), tolerance_s + window);
}

TEST(RecedingCore, CrustControlledFollowsTheShrinkingCoreLaw) {
  const auto oracle = closed_form(0.02 / 4.0);
  ASSERT_LT(oracle.tau_film, 0.02 * oracle.tau_crust) << "the crust should control";
  const ShrinkingCore crust_only{0.0, oracle.tau_crust};
  expect_follows(isothermal_core(0.02, 4.0), crust_only, oracle.tau_film + 1e-3 * oracle.tau_crust);
}

TEST(RecedingCore, FilmAndCrustInSeriesFollowTheClosedForm) {
  const auto oracle = closed_form(0.9 / 1.2);
  ASSERT_GT(oracle.tau_film, 0.2 * oracle.tau_crust) << "both resistances should matter";
  expect_follows(isothermal_core(0.9, 1.2), oracle, 1e-3 * oracle.time_at(1.0));
}

}  // namespace
}  // namespace kiln::particles
