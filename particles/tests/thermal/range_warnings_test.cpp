// Issue 13, item 10 (particle side): a run that leaves the range of the particle models says so
// once, naming the particle, the time and the value. Oracles: the wet-bulb temperature (an
// evaporating bead in cold dry air settles below 0 C; in warm air it does not) and the water the
// pores hold (porosity x volume x rho_l, what insertion allows).
#include <gtest/gtest.h>

#include "kiln/log/log_capture.hpp"
#include "kiln/properties/water.hpp"
#include "runs/thermal_ledger.hpp"
#include "support/droplet_oracle.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"
#include "thermal/range_warnings.hpp"

namespace kiln::particles {
namespace {

// Wet bulb of a bead at rest (Nu = Sh = 2) in air at T_g and relative humidity rh.
double wet_bulb(double Tg, double rh) {
  return testing::DSquaredLaw{Tg, 101325.0, rh * water::saturation_pressure(Tg)}.wet_bulb_K();
}

std::size_t freezing_warnings_in(double gas_temperature_K, double relative_humidity) {
  testing::DryingSceneOptions o;
  o.drying = "constant_rate";
  o.heat_transfer = "ranz_marshall";
  ThermalCore core(testing::drying_scene(o));
  core.append({3e-3, 290.0, 0.3});
  core.append({3e-3, 290.0, 0.3});
  log::LogCapture log;
  testing::run_windows(core, testing::dry_air(gas_temperature_K, 0.0, relative_humidity), 600.0, 10.0);
  return log.count("below 273.15 K: kiln has no ice model");
}

TEST(RangeWarnings, LiquidWaterBelowFreezingIsSaidOncePerCause) {
  // Air at 278.15 K and RH 0.1: the bead's wet bulb is below 0 C (and the gas is not); at 280 K and
  // RH 0.9 it is above.
  ASSERT_LT(wet_bulb(278.15, 0.1), 273.15);
  ASSERT_GT(wet_bulb(280.0, 0.9), 273.15);
  EXPECT_EQ(freezing_warnings_in(278.15, 0.1), 1u) << "the particles, once for two particles and 60 windows";
  EXPECT_EQ(freezing_warnings_in(280.0, 0.9), 0u);
  EXPECT_EQ(freezing_warnings_in(263.15, 0.5), 2u) << "the particles and the gas around them";
}

// RH 1.5 on a cold bead: condensation fills it past the pores (X = 0.416 here, what insertion
// allows) up to X = 0.83; the excess is a surface film, said once, that dries first when the gas
// turns dry: the bead keeps its wet surface (no crust) until it is back below the pores' water.
TEST(RangeWarnings, CondensationBeyondThePoresIsAFilmThatDriesFirst) {
  testing::DryingSceneOptions o;  // receding core, critical moisture 0.12, porosity 0.5
  ThermalCore core(testing::drying_scene(o));
  core.append({3e-3, 280.0, 0.40});
  ThermalLedger ledger(core);
  const double pores = pore_water_kg(core.material(), 3e-3) / core.dry_mass_kg()[0];
  log::LogCapture log;
  testing::run_windows(core, testing::dry_air(300.0, 0.0, 1.5), 3000.0, 10.0, [&](double) { ledger.add_window(core); });
  const double X = core.moisture_kg()[0] / core.dry_mass_kg()[0];
  EXPECT_GT(X, 1.5 * pores);
  EXPECT_EQ(log.count("more than its pores take"), 1u);
  EXPECT_NE(log.text().find(fmt::format("({:.4g} kg/kg at [material] porosity = 0.5)", pores)), std::string::npos)
      << log.text();
  bool crust_with_film = false;
  testing::run_windows(core, testing::dry_air(373.15, 1.0), 3000.0, 10.0, [&](double) {
    ledger.add_window(core);
    const double x = core.moisture_kg()[0] / core.dry_mass_kg()[0];
    crust_with_film |= x > pores && core.regime(0) != Regime::wet_surface;
  }, 3000.0);
  EXPECT_FALSE(crust_with_film) << "the film evaporates from the wet surface first";
  EXPECT_LT(core.moisture_kg()[0] / core.dry_mass_kg()[0], 0.12) << "and then the pores dry (receding core)";
  EXPECT_EQ(ledger.close(core).verdict(1e-9), "");
}

}  // namespace
}  // namespace kiln::particles
