// The conservation ledger: sources in a closed box and a through-flow channel.
#include <gtest/gtest.h>

#include <cmath>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

// A closed lid-driven box of air (the lid stirs the gas) with a heat source, a vapour source and
// the enthalpy that vapour brings, in a box-shaped region.
std::string closed_box(double heat, double vapour, double vapour_enthalpy) {
  return fmt::format(R"(
[fluid]
[fluid.initial]
temperature_K = 320.0
vapour_mass_fraction = 0.005
{grid}{gas}[fluid.time]
courant = 1.0
[fluid.prescribed]
{region}{bc})",
                     fmt::arg("region", testing::region_box({0.02, 0.02, -1.0}, {0.05, 0.06, 1.0},
                                                            fmt::format("heat_source_W_m3 = {}\nvapour_source_kg_m3_s = {}\n"
                                                                        "vapour_enthalpy_source_W_m3 = {}\n",
                                                                        heat, vapour, vapour_enthalpy))),
                     fmt::arg("grid", testing::grid({0.1, 0.1, 0.003125}, {32, 32, 1})), fmt::arg("gas", testing::humid_air_gas(320.0)),
                     fmt::arg("bc", testing::planar(testing::wall, testing::wall, testing::wall,
                                                    R"(type = "wall", velocity_m_s = [0.2, 0.0, 0.0])")));
}

TEST(Balance, SourcesInAClosedBoxRaiseStorageByExactlyTheIntegratedSource) {
  const double q = 2.0e4, sv = 1.0e-2, qv = 5.0e3;
  FluidSolver s(SceneFile::parse(closed_box(q, sv, qv)));
  s.advance(0.0, 1.0);
  // oracle: the integral of the prescribed sources over the region (the 6 x 8 cells whose centres
  // lie in [0.02, 0.05] x [0.02, 0.06] m: 0.01875 <= x <= 0.04844, so 0.028125 x 0.0375 m ... counted
  // from the cell centres) times the elapsed time
  const double h = 0.1 / 32;
  int cells = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const double x = (i + 0.5) * h, y = (j + 0.5) * h;
      cells += (x >= 0.02 && x <= 0.05 && y >= 0.02 && y <= 0.06) ? 1 : 0;
    }
  const double volume = cells * h * h * 0.003125;
  const auto& init = s.initial();
  const auto& tot = s.totals();
  const double energy_gain = tot.energy.stored - init.energy.stored;
  const double vapour_gain = tot.vapour.stored - init.vapour.stored;
  EXPECT_NEAR(energy_gain / ((q + qv) * volume * 1.0), 1.0, 1e-10);
  EXPECT_NEAR(vapour_gain / (sv * volume * 1.0), 1.0, 1e-10);
  EXPECT_EQ(tot.energy.in, 0.0);
  EXPECT_EQ(tot.energy.out, 0.0);
  // the lid really stirs the box: the gas is not at rest
  const auto f = s.gas_fields();
  double umax = 0.0;
  for (const double u : f.gas_velocity()) umax = std::max(umax, std::abs(u));
  EXPECT_GT(umax, 0.02);
}

TEST(Balance, ThroughFlowLedgerClosesForEnergyVapourAndMass) {
  // hot humid inlet on the left, outlet on the right, heat and vapour sources inside, fixed-
  // temperature walls: stored change = in - out + wall + source for every quantity.
  const std::string text = R"(
[fluid]
gravity_m_s2 = [0.0, -9.81, 0.0]
[fluid.initial]
temperature_K = 300.0
)" + testing::grid({0.4, 0.1, 0.00625}, {64, 16, 1}) + testing::humid_air_gas(350.0) + R"([fluid.prescribed]
[[fluid.prescribed.region]]
shape = "cylinder"
axis = "z"
centre_m = [0.2, 0.05, 0.0]
radius_m = 0.03
heat_source_W_m3 = -3.0e4
vapour_source_kg_m3_s = 0.02
vapour_enthalpy_source_W_m3 = 5.0e4
)" + testing::planar(R"(type = "inlet", normal_velocity_m_s = 0.5, temperature_K = 400.0, relative_humidity = 0.05)",
                                                  testing::outlet, R"(type = "wall", temperature_K = 330.0)", testing::wall);
  FluidSolver s(SceneFile::parse(text));
  s.advance(0.0, 0.5);
  const auto& init = s.initial();
  const auto& t = s.totals();
  const double energy_scale = std::abs(t.energy.in) + std::abs(t.energy.out) + std::abs(t.energy.source) + std::abs(t.energy.wall);
  EXPECT_NEAR(t.energy.imbalance(init.energy.stored) / energy_scale, 0.0, 1e-10);
  const double vapour_scale = t.vapour.in + t.vapour.out + std::abs(t.vapour.source);
  EXPECT_NEAR(t.vapour.imbalance(init.vapour.stored) / vapour_scale, 0.0, 1e-10);
  EXPECT_NE(t.energy.wall, 0.0);
  // mass: the vapour source also enters continuity (there is an outlet), to the solver tolerance
  EXPECT_NEAR(t.mass.source, t.vapour.source, 1e-12 * t.mass.in);
  EXPECT_NEAR(t.mass.imbalance(init.mass.stored) / t.mass.in, 0.0, 1e-6);
}

// Evaporated water brings its latent heat with it as vapour, and the gas keeps it there: vapour
// that enters at the gas's own temperature does not heat the gas (first law for adiabatic mixing).
// The enthalpy the particles send is relative to liquid water at 298.15 K (PROTOCOL.md section 5).
// Oracle values: IAPWS-95 (Wagner & Pruss 2002, via python3-iapws), h_fg(298.15 K) = 2441.676 kJ/kg;
// saturated vapour at 350 K minus liquid at 298.15 K: 2532.898 kJ/kg.
std::string humid_box(double T, double vapour, double vapour_enthalpy, const std::string& x_min, const std::string& x_max) {
  return fmt::format(R"(
[fluid]
[fluid.initial]
temperature_K = {T}
vapour_mass_fraction = 0.01
{grid}{gas}conductivity_W_mK = 0.03
heat_capacity_J_kgK = 1010.0
vapour_diffusivity_m2_s = 3.0e-5
[fluid.prescribed]
{region}{bc})",
                     fmt::arg("T", T),
                     fmt::arg("region", testing::region_box({0.0, 0.0, -1.0}, {0.1, 0.1, 1.0},
                                                            fmt::format("vapour_source_kg_m3_s = {}\nvapour_enthalpy_source_W_m3 = {}\n",
                                                                        vapour, vapour_enthalpy))),
                     fmt::arg("bc", testing::through_x(x_min, x_max)),
                     fmt::arg("grid", testing::grid({0.1, 0.1, 0.00625}, {16, 16, 1})),
                     fmt::arg("gas", testing::constant_gas(1.0, 2.0e-5)));
}

double max_temperature_change(const FluidSolver& s, double T0) {
  double worst = 0.0;
  for_each_cell(s.grid().layout(), [&](int, int, int, std::ptrdiff_t p) {
    worst = std::max(worst, std::abs(s.state().T[static_cast<std::size_t>(p)] - T0));
  });
  return worst;
}

TEST(GasEnergy, VapourAtTheReferenceTemperatureLeavesTheGasTemperatureUnchanged) {
  const double sv = 1e-3, h_fg = 2441.676e3;  // kg/(m3 s); J/kg, IAPWS-95 at 298.15 K
  FluidSolver s(SceneFile::parse(humid_box(298.15, sv, sv * h_fg, testing::symmetry, testing::symmetry)));
  s.advance(0.0, 1.0);
  // had the latent heat gone into the temperature: sv h_fg / (rho c_p) = 2.4 K in this second
  const double latent_rise = sv * h_fg / (1.0 * 1010.0);
  EXPECT_LT(max_temperature_change(s, 298.15), 1e-3 * latent_rise);
  // the vapour is there, and the energy books hold its enthalpy: stored change = source = sv h_fg V t
  const double volume = 0.1 * 0.1 * 0.00625;
  EXPECT_NEAR((s.totals().vapour.stored - s.initial().vapour.stored) / (sv * volume), 1.0, 1e-9);
  EXPECT_NEAR((s.totals().energy.stored - s.initial().energy.stored) / (sv * h_fg * volume), 1.0, 1e-9);
}

TEST(GasEnergy, WithoutTheVapourEquationTheLatentHeatLeavesWithTheVapourAndTheBooksClose) {
  const double sv = 1e-3, h_fg = 2441.676e3;
  std::string text = humid_box(298.15, sv, sv * h_fg, testing::symmetry, testing::symmetry);
  text.replace(text.find("[fluid]\n"), 8, "[fluid]\nvapour = false\n");
  FluidSolver s(SceneFile::parse(text));
  ASSERT_FALSE(s.solves_vapour());
  s.advance(0.0, 1.0);
  EXPECT_LT(max_temperature_change(s, 298.15), 1e-3 * sv * h_fg / 1010.0);
  const auto& t = s.totals();
  const double volume = 0.1 * 0.1 * 0.00625;
  EXPECT_NEAR(t.energy.source / (sv * h_fg * volume), 1.0, 1e-9);  // what the particles sent
  // gone with the untracked vapour: L(298.15 K) of kiln::water (Clausius-Clapeyron on its saturation
  // curve) is 2441.89 kJ/kg, 9e-5 above IAPWS-95's
  EXPECT_NEAR(t.energy.out / (sv * h_fg * volume), 1.0, 2e-4);
  EXPECT_NEAR(t.energy.imbalance(s.initial().energy.stored), 0.0, 1e-9 * sv * h_fg * volume);
}

TEST(GasEnergy, VapourAtTheGasTemperatureHeatsAFlowingGasOnlyByItsLargerHeatCapacity) {
  // 350 K gas through the box; saturated vapour of 350 K enters everywhere. The vapour's sensible
  // enthalpy above 298.15 K (h_v(350 K) - h_fg(298.15 K) = 91.2 kJ/kg, as vapour of c_p ~ 1.76 kJ/(kg K))
  // exceeds the gas's c_p (T - 298.15 K) = 52.4 kJ/kg, so the gas warms a little, by
  // sv (91.2 - 52.4) kJ/kg per unit volume: 1.6 % of the latent heat's 2.5 MJ/kg.
  const double sv = 1e-3, h_v = 2532.898e3, h_fg_ref = 2441.676e3;
  const char* inlet = R"(type = "inlet", normal_velocity_m_s = 0.05, temperature_K = 350.0, vapour_mass_fraction = 0.01)";
  FluidSolver s(SceneFile::parse(humid_box(350.0, sv, sv * h_v, inlet, testing::outlet)));
  s.advance(0.0, 1.0);
  const double latent_rise = sv * h_v / (1.0 * 1010.0);  // the whole vapour enthalpy as temperature
  const double sensible_excess = sv * (h_v - h_fg_ref - 1010.0 * (350.0 - 298.15)) / 1010.0;  // K/s
  const double dT = max_temperature_change(s, 350.0);
  EXPECT_GT(dT, 0.0);
  EXPECT_LT(dT, 1.2 * sensible_excess);
  EXPECT_LT(dT, 0.02 * latent_rise);
}

// Without the vapour equation (a coupled heat-only scene) the gas keeps its vapour field exactly
// and holds none of the arrays only that equation uses; nothing else of the gas changes.
TEST(VapourTransport, StoppedItLeavesYAsItWasAndTheRestOfTheGasUnchanged) {
  const auto scene = SceneFile::parse(closed_box(2.0e4, 0.0, 0.0));
  FluidSolver solved(scene), unsolved(scene);
  unsolved.stop_vapour_transport();
  for (FluidSolver* s : {&solved, &unsolved}) {  // a humid left half: diffusion and the stirring would mix it
    const auto& l = s->grid().layout();
    for_each_cell(l, [&](int i, int, int, std::ptrdiff_t p) {
      if (i < 16) s->state().Y[static_cast<std::size_t>(p)] = 0.02;
    });
    s->state_changed();
  }
  const std::vector<double> Y0 = unsolved.state().Y;
  solved.advance(0.0, 1.0);
  unsolved.advance(0.0, 1.0);
  EXPECT_TRUE(solved.solves_vapour());
  EXPECT_FALSE(unsolved.solves_vapour());
  EXPECT_NE(solved.state().Y, Y0);
  EXPECT_EQ(unsolved.state().Y, Y0);
  EXPECT_TRUE(unsolved.state().diffusivity.empty());
  EXPECT_TRUE(unsolved.state().vapour_source.empty());
  EXPECT_EQ(solved.state().T, unsolved.state().T);
  EXPECT_EQ(solved.state().p, unsolved.state().p);
  EXPECT_THROW(unsolved.stop_vapour_transport(), FluidError);  // only before the first step
}

}  // namespace
}  // namespace kiln::fluid
