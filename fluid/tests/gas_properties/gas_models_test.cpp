// The gas models against published properties of air (Incropera et al., Fundamentals of Heat and
// Mass Transfer, 6th ed., Table A.4 at 300 K and 1 atm; Table A.8 for water vapour in air) and the
// ideal-gas law, and the constant gas against the numbers of its scene.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gas_properties/constant_gas.hpp"
#include "gas_properties/humid_air_gas.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::fluid {
namespace {

template <class Gas>
Gas gas(const std::string& keys) {
  return Gas(SceneFile::parse("[gas]\n" + keys, "gas_test.toml").table("gas"));
}

struct Properties {
  double mu, k, D;
};

Properties at(const GasModel& g, double T) {
  std::vector<double> t{T}, mu(1), k(1), D(1);
  g.evaluate(t, mu, k, D);
  return {mu[0], k[0], D[0]};
}

constexpr double gas_constant = 8.314462618, air_molar_mass = 0.0289647, water_molar_mass = 0.01801528;

TEST(HumidAirGas, DryAirAt300KMatchesIncroperaTableA4) {
  const auto g = gas<HumidAirGas>("reference_temperature_K = 300.0\n");
  // ideal gas: p M / (R T) = 1.1766 kg/m3 (Table A.4 lists 1.1614, from an older equation of state)
  EXPECT_NEAR(g.density(), 101325.0 * air_molar_mass / (gas_constant * 300.0), 1e-3 * 1.177);
  EXPECT_NEAR(g.density(), 1.177, 1e-3);
  EXPECT_NEAR(g.heat_capacity() / 1007.0, 1.0, 5e-3);
  const auto p = at(g, 300.0);
  EXPECT_NEAR(p.mu / 184.6e-7, 1.0, 0.01);
  EXPECT_NEAR(p.k / 26.3e-3, 1.0, 0.015);
  EXPECT_TRUE(g.temperature_dependent());
  EXPECT_DOUBLE_EQ(g.pressure(), 101325.0);
  // speed of sound of air at 300 K: sqrt(1.4 x 287 x 300) = 347 m/s
  EXPECT_NEAR(g.speed_of_sound(300.0) / 347.2, 1.0, 3e-3);
  ASSERT_TRUE(g.fitted_temperatures().has_value());
  EXPECT_EQ(*g.fitted_temperatures(), (std::pair{250.0, 650.0}));
}

TEST(HumidAirGas, ViscosityAndConductivityFollowTheLocalTemperature) {
  const auto g = gas<HumidAirGas>("reference_temperature_K = 300.0\n");
  // Table A.4 at 400 K and 600 K
  EXPECT_NEAR(at(g, 400.0).mu / 230.1e-7, 1.0, 0.01);
  EXPECT_NEAR(at(g, 600.0).mu / 305.8e-7, 1.0, 0.01);
  EXPECT_NEAR(at(g, 400.0).k / 33.8e-3, 1.0, 0.015);
  // at 600 K Table A.4 (older data) lies 2.3 % above Lemmon & Jacobsen (2004), which kiln::air fits
  EXPECT_NEAR(at(g, 600.0).k / 46.9e-3, 1.0, 0.03);
}

TEST(HumidAirGas, HumidDensityIsTheIdealMixtures) {
  const double T = 350.0, p = 90000.0, Y = 0.05;
  const auto g = gas<HumidAirGas>("reference_temperature_K = 350.0\nreference_vapour_mass_fraction = 0.05\npressure_Pa = 90000.0\n");
  const double molar_mass = 1.0 / (Y / water_molar_mass + (1 - Y) / air_molar_mass);
  EXPECT_NEAR(g.density() / (p * molar_mass / (gas_constant * T)), 1.0, 1e-4);
  EXPECT_DOUBLE_EQ(g.pressure(), 90000.0);
}

TEST(HumidAirGas, VapourDiffusivityIsThatOfWaterInAir) {
  // Table A.8: water vapour in air at 298 K and 1 atm, D = 0.26e-4 m2/s; D ~ 1/p
  const auto g = gas<HumidAirGas>("reference_temperature_K = 298.0\n");
  EXPECT_NEAR(at(g, 298.0).D / 0.26e-4, 1.0, 0.05);
  const auto low = gas<HumidAirGas>("reference_temperature_K = 298.0\npressure_Pa = 50662.5\n");
  EXPECT_NEAR(at(low, 298.0).D / at(g, 298.0).D, 2.0, 1e-12);
  // without a vapour equation the diffusivity is not asked for: an empty span stays untouched
  std::vector<double> t{300.0}, mu(1), k(1);
  g.evaluate(t, mu, k, {});
  EXPECT_GT(mu[0], 0.0);
}

TEST(ConstantGas, ReturnsItsSceneNumbersAndDefaults) {
  const auto g = gas<ConstantGas>("density_kg_m3 = 1.5\nviscosity_Pa_s = 0.01\nconductivity_W_mK = 0.5\n");
  EXPECT_DOUBLE_EQ(g.density(), 1.5);
  EXPECT_DOUBLE_EQ(g.heat_capacity(), 1006.0);
  EXPECT_DOUBLE_EQ(g.pressure(), 101325.0);
  EXPECT_FALSE(g.temperature_dependent());
  EXPECT_EQ(g.speed_of_sound(300.0), 0.0);
  EXPECT_FALSE(g.fitted_temperatures().has_value());
  std::vector<double> t{300.0, 900.0}, mu(2), k(2), D(2);
  g.evaluate(t, mu, k, D);
  EXPECT_EQ(mu, (std::vector<double>{0.01, 0.01}));
  EXPECT_EQ(k, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(D, (std::vector<double>{2.5e-5, 2.5e-5}));
}

TEST(ConstantGas, RefusesANonPositiveDensity) {
  EXPECT_THROW((void)gas<ConstantGas>("density_kg_m3 = 0.0\nviscosity_Pa_s = 0.01\n"), SceneError);
  EXPECT_THROW((void)gas<ConstantGas>("density_kg_m3 = 1.0\n"), SceneError);  // viscosity is required
}

}  // namespace
}  // namespace kiln::fluid
