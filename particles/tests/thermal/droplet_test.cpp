// A pure water droplet at rest in dry air, started at its wet-bulb temperature, follows the d^2 law
// (support/droplet_oracle.hpp). At Re = 0 (Nu = Sh = 2) the wet bulb does not depend on d, so the
// temperature stays at T_w while the droplet shrinks. Once its water is gone, nothing is left: it
// is evaporated (no mass, no enthalpy), the books close, and it exchanges nothing more; a droplet
// that carried solids leaves a dry residue that heats up to the gas.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/properties/humid_air.hpp"
#include "runs/thermal_ledger.hpp"
#include "support/droplet_oracle.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"
#include "thermal/thermal_batch.hpp"

namespace kiln::particles {
namespace {

constexpr double Tg = 373.15, d0 = 200e-6;

TEST(Droplet, LifetimeFollowsTheDSquaredLaw) {
  const testing::DSquaredLaw law{Tg};
  const double Tw = law.wet_bulb_K();
  const double K = law.evaporation_constant_m2_per_s();
  const double lifetime = law.lifetime_s(d0);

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

// A droplet drying at a constant rate (no crust) at rtol 1e-8; with solids when dry_density > 0.
testing::DryingSceneOptions constant_rate_droplet(double dry_density, double solid_cp, double porosity) {
  testing::DryingSceneOptions o;
  o.dry_density = dry_density;
  o.solid_cp = solid_cp;
  o.porosity = porosity;
  o.critical_moisture = 0.0;
  o.drying = "constant_rate";
  o.integrator = "model = \"cvode\"\nrtol = 1e-8";
  return o;
}

// Issue 13, item 1: the 49.2 um droplet in still air at 293.15 K and RH 0.025 (constant_rate, fuller,
// rtol 1e-8, windows of 0.01 s, 3 s) went NaN after dry-out, kept regime 0 and reported 298.15 K.
TEST(Droplet, EvaporatedDropletIsGoneAndTheBooksClose) {
  constexpr double T_gas = 293.15, rh = 0.025, d_start = 49.2e-6, window = 0.01;
  const testing::DSquaredLaw law{T_gas, 101325.0, rh * water::saturation_pressure(T_gas)};
  const double Tw = law.wet_bulb_K(), lifetime = law.lifetime_s(d_start);
  ThermalCore core(testing::drying_scene(constant_rate_droplet(0.0, 0.0, 0.0)));
  core.append({d_start, Tw, 0.0});
  ThermalLedger ledger(core);
  double gone_at = -1;
  testing::run_windows(core, testing::dry_air(T_gas, 0.0, rh), 3.0, window, [&](double t) {
    ledger.add_window(core);
    ASSERT_TRUE(std::isfinite(core.temperature_K()[0]) && std::isfinite(core.moisture_kg()[0])) << "t = " << t;
    if (!core.evaporated(0)) {
      EXPECT_NEAR(core.temperature_K()[0], Tw, 1e-3) << "t = " << t;
      return;
    }
    if (gone_at < 0) gone_at = t;
    EXPECT_EQ(core.regime(0), Regime::evaporated);
    EXPECT_EQ(core.moisture_kg()[0], 0.0);
    EXPECT_EQ(core.mass_kg(0), 0.0);
    EXPECT_EQ(core.diameter_m()[0], 0.0);
    EXPECT_EQ(core.enthalpy_J(0), 0.0);
    EXPECT_EQ(core.temperature_K()[0], T_gas) << "an evaporated droplet shows the gas it went into";
    if (t > gone_at) {  // it exchanges nothing more
      EXPECT_EQ(core.exchange().vapour_released_kg[0], 0.0);
      EXPECT_EQ(core.exchange().heat_from_gas_J[0], 0.0);
    }
  });
  ASSERT_GT(gone_at, 0) << "the droplet never evaporated (d^2 law: " << lifetime << " s)";
  EXPECT_NEAR(gone_at, lifetime, 1e-3 * lifetime + window);
  const auto closure = ledger.close(core);
  EXPECT_LT(closure.energy_relative_residual(), 1e-12);
  EXPECT_LT(closure.water_relative_residual(), 1e-12);
  std::printf("droplet evaporated at %.4f s, d^2 law %.4f s (wet bulb %.3f K)\n", gone_at, lifetime, Tw);
}

// The same droplet carrying a little solid (1 kg/m3 of particle volume: 0.1 % of its mass) keeps
// its size and leaves a dry residue, which then heats up to the gas (lumped, Bi << 1) and stays.
TEST(Droplet, DropletWithSolidsLeavesADryResidueThatHeatsUpToTheGas) {
  constexpr double T_gas = 373.15, d_start = 49.2e-6, window = 0.01;
  ThermalCore core(testing::drying_scene(constant_rate_droplet(1.0, 1000.0, 0.999)));
  core.append({d_start, T_gas, 990.0});
  ThermalLedger ledger(core);
  const double dry_mass = core.dry_mass_kg()[0];
  double dried_at = -1;
  testing::run_windows(core, testing::dry_air(T_gas, 0.0), 2.0, window, [&](double t) {
    ledger.add_window(core);
    ASSERT_TRUE(std::isfinite(core.temperature_K()[0]) && std::isfinite(core.moisture_kg()[0])) << "t = " << t;
    EXPECT_FALSE(core.evaporated(0));
    if (core.regime(0) != Regime::dry) return;
    if (dried_at < 0) dried_at = t;
    EXPECT_EQ(core.mass_kg(0), dry_mass);
    EXPECT_EQ(core.diameter_m()[0], d_start);
    // A residue of 6e-14 kg has a thermal time constant rho_s c_s d^2 / (12 k) of about 1e-5 s.
    if (t >= dried_at + window) {
      EXPECT_NEAR(core.temperature_K()[0], T_gas, 1e-6) << "t = " << t;
    }
  });
  ASSERT_GT(dried_at, 0) << "the droplet never dried";
  EXPECT_EQ(ledger.close(core).verdict(1e-9), "");
}

}  // namespace
}  // namespace kiln::particles
