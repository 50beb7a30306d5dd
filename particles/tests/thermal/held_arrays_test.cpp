// Issue 6: a scene computes only the models it names. A heat-only core (no [drying]) holds no
// moisture or vapour array at all, per particle or per window; a drying core holds them; droplet
// arrays exist only for droplets. ThermalCore::arrays() lists what the core holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles {
namespace {

std::set<std::string> names(const ThermalCore& core) {
  std::set<std::string> out;
  for (const auto& a : core.arrays()) out.insert(a.name);
  return out;
}

// Ten beads through three windows of hot air, then one leaves (swap_remove keeps every array in step).
ThermalCore run_beads(const std::string& drying, double dry_density = 1200.0) {
  testing::DryingSceneOptions o;
  o.drying = drying;
  o.dry_density = dry_density;
  o.integrator = "model = \"cvode\"";
  ThermalCore core(testing::drying_scene(o));
  for (int i = 0; i < 10; ++i) core.append({(1.0 + 0.2 * i) * 1e-3, 293.15, 0.3});
  testing::run_windows(core, testing::dry_air(373.15, 1.0), 3.0, 1.0);
  core.swap_remove(3);
  core.advance(3.0, 1.0, {}, {});  // a window without gas: the no-gas path sizes the same arrays
  return core;
}

bool names_water(const std::string& name) {
  return name.find("moisture") != std::string::npos || name.find("vapour") != std::string::npos;
}

const std::set<std::string> heat_arrays{"dry_mass_kg",
                                        "diameter_m",
                                        "state",
                                        "temperature_K",
                                        "window.gas_temperature_K",
                                        "window.heat_conductance_W_per_K",
                                        "window.external_heat_W",
                                        "exchange.heat_from_gas_J",
                                        "exchange.external_heat_J"};

TEST(ThermalCoreArrays, AHeatOnlyCoreHoldsNoMoistureOrVapourArray) {
  const ThermalCore core = run_beads("");
  ASSERT_EQ(core.size(), 9u);
  EXPECT_EQ(names(core), heat_arrays);
  for (const auto& a : core.arrays()) EXPECT_FALSE(names_water(a.name)) << a.name;
  EXPECT_TRUE(core.moisture_kg().empty());
  // dry mass, diameter, 2 states (H, E_gas), T, 3 window constants, 2 exchanged heats: 10 doubles.
  EXPECT_EQ(core.bytes_per_particle(), 10.0 * sizeof(double));
}

TEST(ThermalCoreArrays, ADryingCoreHoldsTheMoistureArraysTheHeatOnlyCoreLeavesOut) {
  const ThermalCore heat = run_beads(""), drying = run_beads("receding_core");
  const auto held = names(drying);
  for (const char* n : {"critical_moisture_kg", "moisture_scale_kg", "dried_out", "moisture_kg", "window.pressure_Pa",
                        "window.log_gas_air_pressure", "window.film_conductance_kg_per_s",
                        "window.vapour_diffusivity_m2_per_s", "exchange.vapour_released_kg", "exchange.vapour_enthalpy_J"})
    EXPECT_TRUE(held.contains(n)) << n;
  EXPECT_TRUE(std::ranges::includes(held, heat_arrays));
  EXPECT_FALSE(held.contains("window.film_temperature_K")) << "droplet arrays only for droplets";
  // The drying core's bytes beyond the heat-only one: at least its arrays the heat-only core lacks.
  double only_drying = 0;
  for (const auto& a : drying.arrays())
    if (!heat_arrays.contains(a.name)) only_drying += static_cast<double>(a.bytes) / static_cast<double>(drying.size());
  EXPECT_GE(drying.bytes_per_particle(), heat.bytes_per_particle() + only_drying);
  EXPECT_GT(only_drying, 0.0);
  std::printf("bytes per particle: heat only %.0f, receding core %.0f\n", heat.bytes_per_particle(),
              drying.bytes_per_particle());
}

TEST(ThermalCoreArrays, OnlyDropletsHoldTheArraysThatRebuildTheirFilm) {
  const ThermalCore droplets = run_beads("constant_rate", 0.0);
  const auto held = names(droplets);
  for (const char* n : {"window.reynolds_per_m", "window.prandtl", "window.schmidt", "window.porosity",
                        "window.gas_conductivity", "window.film_temperature_K"})
    EXPECT_TRUE(held.contains(n)) << n;
  EXPECT_FALSE(names(run_beads("constant_rate")).contains("window.schmidt"));
}

}  // namespace
}  // namespace kiln::particles
