// Extreme but legal settings: 120 m/s into a packed bed (the coke-silo seed's inlet speed,
// zhou-2025-coke-silo-cfd-dem.txt section 3), porosity 0.35 next to free gas, gas from 300 K to
// 800 K. Expected: no NaN and bounded scalars, or a clear error naming the setting.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string_view>

#include "support/cases.hpp"
#include "kiln/testing/error_of.hpp"

namespace kiln::fluid {
namespace {

std::string silo_slot(const std::string& time_table) {
  return fmt::format(R"(
[fluid]
vapour = true
[fluid.initial]
temperature_K = 300.0
{grid}{gas}[fluid.turbulence]
model = "constant_eddy_viscosity"
eddy_viscosity_Pa_s = 0.01
[fluid.time]
{time}
[fluid.prescribed]
porosity = 1.0
{region}[fluid.prescribed.drag]
model = "gidaspow"
particle_diameter_m = 0.06
{bc}[[fluid.boundaries.patch]]
side = "x_min"
min_m = [0.0, 0.35, -1.0]
max_m = [0.0, 0.6, 1.0]
type = "inlet"
normal_velocity_m_s = 120.0
temperature_K = 800.0
vapour_mass_fraction = 0.05
)",
                     fmt::arg("time", time_table),
                     fmt::arg("region", testing::region_box({0.5, -1.0, -1.0}, {1.5, 2.0, 1.0}, "porosity = 0.35\n")), fmt::arg("grid", testing::grid({2.0, 1.0, 0.24}, {40, 20, 1})),
                     fmt::arg("gas", testing::humid_air_gas(500.0)),
                     fmt::arg("bc", testing::planar(testing::wall, testing::wall, testing::wall, testing::outlet)));
}

TEST(Extremes, JetAt120MetresPerSecondIntoAPackedBedStaysFiniteAndBounded) {
  FluidSolver s(SceneFile::parse(silo_slot("courant = 1.0")));
  s.advance(0.0, 0.3);
  const auto f = s.gas_fields();
  double umax = 0.0;
  for (std::size_t c = 0; c < s.cells().cell_count(); ++c) {
    ASSERT_TRUE(std::isfinite(f.gas_pressure()[c]));
    for (int d = 0; d < 3; ++d) ASSERT_TRUE(std::isfinite(f.gas_velocity()[3 * c + static_cast<std::size_t>(d)]));
    EXPECT_GE(f.gas_temperature()[c], 300.0 - 1e-9);
    EXPECT_LE(f.gas_temperature()[c], 800.0 + 1e-9);
    EXPECT_GE(f.vapour_mass_fraction()[c], -1e-12);
    EXPECT_LE(f.vapour_mass_fraction()[c], 0.05 + 1e-12);
    umax = std::max(umax, std::abs(f.gas_velocity()[3 * c]));
  }
  EXPECT_GT(umax, 50.0);  // the jet is there
  const auto& t = s.totals();
  EXPECT_NEAR(t.mass.imbalance(s.initial().mass.stored) / t.mass.in, 0.0, 1e-6);
  EXPECT_NEAR(t.energy.imbalance(s.initial().energy.stored) / (std::abs(t.energy.in) + std::abs(t.energy.out)), 0.0, 1e-10);
  // the hot gas has entered the bed region (x > 0.5 m)
  const auto c = s.cell_at({0.6, 0.475, 0.1});
  EXPECT_GT(f.gas_temperature()[c], 310.0);
}

TEST(Extremes, FixedStepTooLargeForTheInletSpeedIsAClearError) {
  FluidSolver s(SceneFile::parse(silo_slot("time_step_s = 0.01")));
  try {
    s.advance(0.0, 0.1);
    FAIL() << "expected a FluidError";
  } catch (const FluidError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("time_step_s = 0.01"), std::string::npos) << m;
    EXPECT_NE(m.find("Courant number of 24"), std::string::npos) << m;  // 120 m/s * 0.01 s / 0.05 m
    EXPECT_NE(m.find("max_courant"), std::string::npos) << m;
  }
}

TEST(Extremes, HeatSinkThatWouldFreezeTheGasIsAClearError) {
  std::string text = silo_slot("courant = 1.0");
  text.replace(text.find("porosity = 0.35"), 15, "porosity = 0.35\nheat_source_W_m3 = -1.0e9");
  FluidSolver s(SceneFile::parse(text));
  try {
    s.advance(0.0, 0.1);
    FAIL() << "expected a FluidError";
  } catch (const FluidError& e) {
    EXPECT_NE(std::string(e.what()).find("heat_source"), std::string::npos) << e.what();
  }
}


// ---- a gas that leaves every range a gas can be in, and sources no particle can send (issue 13) ----

std::string heated_box(const std::string& prescribed) {
  return fmt::format(R"(
{grid}{gas}[fluid.initial]
velocity_m_s = [0.5, 0.0, 0.0]
temperature_K = 373.15
[fluid.time]
courant = 0.8
[fluid.prescribed]
{prescribed}
{bc})",
                     fmt::arg("prescribed", prescribed), fmt::arg("grid", testing::grid({0.15, 0.09, 0.09}, {5, 3, 3})),
                     fmt::arg("gas", testing::humid_air_gas(373.15)),
                     fmt::arg("bc", testing::through_x(R"(type = "inlet", normal_velocity_m_s = 0.5, temperature_K = 373.15)",
                                                        R"(type = "outlet", pressure_Pa = 101325.0)")));
}

std::string error_of(const std::function<void()>& f) { return kiln::testing::error_of<FluidError>(f); }

TEST(Extremes, ARunawayHeatSourceStopsAtTheFirstStepNamingCellAndTemperature) {
  // 1e12 W/m3 heats the gas by ~3e7 K in one 0.05 s step. On main the run went on, its diffusion
  // sub-steps growing with the temperature, for minutes without a line of output.
  FluidSolver s(SceneFile::parse(heated_box("heat_source_W_m3 = 1e12")));
  const std::string why = error_of([&] { s.advance(0.0, 0.05); });
  EXPECT_NE(why.find("the gas temperature reached"), std::string::npos) << why;
  EXPECT_NE(why.find("at cell (0, 0, 0)"), std::string::npos) << why;
  EXPECT_NE(why.find("which must be finite and in [50, 10000] K"), std::string::npos) << why;
  EXPECT_NE(why.find("heat_source there (1e+12 W/m3) adds more heat"), std::string::npos) << why;
  // 1e6 W/m3 (0.05 s: +50 K) is a strong but possible source: no error
  FluidSolver mild(SceneFile::parse(heated_box("heat_source_W_m3 = 1e6")));
  EXPECT_NO_THROW(mild.advance(0.0, 0.05));
}

TEST(Extremes, EverySourceIsCheckedAgainstTheCatalogueRangeNamingCellAndValue) {
  FluidSolver s(SceneFile::parse(heated_box("")));
  const std::size_t n = s.cells().cell_count();
  auto refused = [&](std::string_view name, std::size_t comps, double bad) {
    std::vector<double> v(comps * n, 0.0);
    v[comps * 4] = bad;  // cell 4 = (4, 0, 0)
    return error_of([&] { s.set_particle_source(name, v); });
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(refused("heat_source", 1, nan).find("particle source heat_source = nan at cell 4 (4, 0, 0), which must be finite"),
            std::string::npos);
  EXPECT_NE(refused("vapour_source", 1, inf).find("vapour_source = inf at cell 4"), std::string::npos);
  EXPECT_NE(refused("vapour_enthalpy_source", 1, -inf).find("vapour_enthalpy_source = -inf"), std::string::npos);
  EXPECT_NE(refused("drag_momentum_explicit", 3, nan).find("drag_momentum_explicit[x] = nan at cell 4"), std::string::npos);
  EXPECT_NE(refused("drag_coefficient", 1, -1.0).find("drag_coefficient = -1 at cell 4 (4, 0, 0), which must be finite and >= 0"),
            std::string::npos);
  EXPECT_NE(refused("solid_volume_fraction", 1, 1.0).find("solid_volume_fraction = 1 at cell 4 (4, 0, 0), which must be "
                                                          "finite and in [0, 1): the gas needs a volume fraction above 0"),
            std::string::npos);
  EXPECT_EQ(refused("heat_source", 1, -1e9), "no error");  // cooling: a sign is no error
}

}  // namespace
}  // namespace kiln::fluid
