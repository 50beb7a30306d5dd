// The low-Mach ideal gas (humid_air with density = "ideal_gas"): a duct whose gas doubles its
// temperature keeps its books to rounding and leaves at the speed mass conservation gives it; scenes
// without it keep the constant density.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/properties/humid_air.hpp"
#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

constexpr double inlet_T = 300.0, inlet_Y = 0.01, inlet_u = 1.0, duct_m = 1.0, cross_m = 0.05;
constexpr double heated_from = 0.25, heated_to = 0.5;  // the heat and vapour sources, m along x

// Plug flow along x (symmetry planes around it): the sources act uniformly across, so the gas at the
// outlet is uniform and its state follows from the balances alone.
std::string heated_duct(double heat_W_m3, double vapour_kg_m3_s, const std::string& density) {
  return fmt::format(R"(
[fluid]
[fluid.initial]
temperature_K = {T}
vapour_mass_fraction = {Y}
[fluid.gas]
model = "humid_air"
reference_temperature_K = {T}
reference_vapour_mass_fraction = {Y}
density = "{density}"
[fluid.numerics]
pressure_tolerance = 1e-13
[fluid.prescribed]
{region}{grid}{bc})",
                     fmt::arg("T", inlet_T), fmt::arg("Y", inlet_Y), fmt::arg("density", density),
                     fmt::arg("region", testing::region_box({heated_from, -1.0, -1.0}, {heated_to, 1.0, 1.0},
                                                            fmt::format("heat_source_W_m3 = {}\nvapour_source_kg_m3_s = {}\n"
                                                                        "vapour_enthalpy_source_W_m3 = {}\n",
                                                                        heat_W_m3, vapour_kg_m3_s,
                                                                        vapour_kg_m3_s * latent_heat_at_reference()))),
                     fmt::arg("grid", testing::grid({duct_m, cross_m, cross_m}, {64, 1, 1})),
                     fmt::arg("bc", testing::through_x(fmt::format(R"(type = "inlet", normal_velocity_m_s = {}, temperature_K = {}, vapour_mass_fraction = {})",
                                                                   inlet_u, inlet_T, inlet_Y))));
}

double relative_imbalance(const QuantityBalance& q, double initial_stored) {
  const double scale = std::abs(q.in) + std::abs(q.out) + std::abs(q.wall) + std::abs(q.source);
  return q.imbalance(initial_stored) / scale;
}

TEST(VariableDensity, HeatedDuctDoublesItsTemperatureWithBooksToRoundingAndTheOutletSpeedOfMassConservation) {
  const double p0 = 101325.0, area = cross_m * cross_m, heated_volume = (heated_to - heated_from) * area;
  const double m_in = humid_air::density(inlet_T, p0, inlet_Y) * inlet_u * area;
  const double sv = 2e-3;  // kg/(m3 s) of vapour in the heated part
  const double m_out = m_in + sv * heated_volume;
  const double Y_out = (m_in * inlet_Y + sv * heated_volume) / m_out;
  // the heat that doubles the temperature: m_out h(T_out, Y_out) = m_in h(T_in, Y_in) + Q with the
  // sensible enthalpy h = c_bar (T - T_ref) of the local c_p, c_bar = c_p at (T + T_ref)/2 (the vapour
  // brings its latent heat at T_ref only, which it keeps)
  const double T_out = 2.0 * inlet_T;
  const auto h = [](double T, double Y) { return humid_air::heat_capacity(0.5 * (T + T_ref), Y) * (T - T_ref); };
  const double Q = m_out * h(T_out, Y_out) - m_in * h(inlet_T, inlet_Y);
  FluidSolver s(SceneFile::parse(heated_duct(Q / heated_volume, sv, "ideal_gas")));
  double t = 0.0;
  for (; t < 4.0; t += 0.5) s.advance(t, 0.5);
  const auto& tot = s.totals();
  const auto& init = s.initial();
  fmt::print("heated duct books, relative imbalance: mass {:.2e}, energy {:.2e}, vapour {:.2e}\n",
             relative_imbalance(tot.mass, init.mass.stored), relative_imbalance(tot.energy, init.energy.stored),
             relative_imbalance(tot.vapour, init.vapour.stored));
  EXPECT_NEAR(relative_imbalance(tot.mass, init.mass.stored), 0.0, 1e-10);
  EXPECT_NEAR(relative_imbalance(tot.energy, init.energy.stored), 0.0, 1e-10);
  EXPECT_NEAR(relative_imbalance(tot.vapour, init.vapour.stored), 0.0, 1e-10);
  // the outlet state from the balances: Y by the vapour's, T by the energy's, rho by the ideal gas
  const auto& l = s.grid().layout();
  const auto last = static_cast<std::size_t>(l.at(63, 0, 0));
  const double rho_out = humid_air::density(T_out, p0, Y_out);
  EXPECT_NEAR(s.state().T[last] / T_out, 1.0, 1e-6);
  EXPECT_NEAR(s.state().Y[last] / Y_out, 1.0, 1e-6);
  EXPECT_NEAR(s.state().rho[last] / rho_out, 1.0, 1e-6);
  const double u_out = s.state().u[0][static_cast<std::size_t>(l.at(64, 0, 0))];
  fmt::print("heated duct: T_out {:.6f} K (oracle {:.6f}), u_out {:.8f} m/s (oracle m_out/(rho_out A) = {:.8f}), "
             "rho_in/rho_out = {:.6f}\n",
             s.state().T[last], T_out, u_out, m_out / (rho_out * area), humid_air::density(inlet_T, p0, inlet_Y) / rho_out);
  EXPECT_NEAR(u_out / (m_out / (rho_out * area)), 1.0, 1e-6);
  EXPECT_GT(u_out, 1.9 * inlet_u);  // the gas leaves at about twice the inlet speed
  // the inlet's mass flux takes the inlet gas's density (not that of the first cell)
  EXPECT_NEAR(s.state().flux[0][static_cast<std::size_t>(l.at(0, 0, 0))] / m_in, 1.0, 1e-14);
}

// A closed box of ideal gas heated uniformly: its pressure rises with its temperature (p_0 / p_init =
// T / T_0 at constant volume and mass), and the heat raises the internal energy, not the enthalpy:
// Q = Delta U = m Delta h - V Delta p_0 (the first law at constant volume; had the compression work
// been left out, the gas would heat by Q / (m c_p) instead of about Q / (m c_v), 29 % less).
TEST(VariableDensity, ClosedBoxHeatedUniformlyFollowsTheFirstLawAtConstantVolume) {
  const double T0 = 300.0, T1 = 330.0, p0 = 101325.0, side = 0.1, volume = side * side * side, t_end = 10.0;
  const double m = humid_air::density(T0, p0, 0.0) * volume;
  const auto h = [](double T) { return humid_air::heat_capacity(0.5 * (T + T_ref), 0.0) * (T - T_ref); };
  const double Q = m * (h(T1) - h(T0)) - volume * p0 * (T1 / T0 - 1.0);
  const std::string text = fmt::format(R"(
[fluid]
vapour = false
[fluid.initial]
temperature_K = {T0}
[fluid.gas]
model = "humid_air"
reference_temperature_K = {T0}
density = "ideal_gas"
[fluid.time]
max_time_step_s = 0.005
[fluid.prescribed]
heat_source_W_m3 = {q}
{grid}{bc})",
                                       fmt::arg("T0", T0), fmt::arg("q", Q / (volume * t_end)),
                                       fmt::arg("grid", testing::grid({side, side, side}, {2, 2, 1})),
                                       fmt::arg("bc", testing::all_sides(testing::wall)));
  FluidSolver s(SceneFile::parse(text));
  s.advance(0.0, t_end);
  const double T = s.state().T[static_cast<std::size_t>(s.grid().layout().at(0, 0, 0))];
  fmt::print("closed box: T {:.4f} K (first law {:.4f}), p0 ratio {:.6f} (T/T0 {:.6f})\n", T, T1,
             s.thermodynamic_pressure() / p0, T1 / T0);
  EXPECT_NEAR((T - T0) / (T1 - T0), 1.0, 1e-3);
  EXPECT_NEAR(s.thermodynamic_pressure() / p0, T1 / T0, 1e-3 * (T1 / T0 - 1.0));
  EXPECT_NEAR(relative_imbalance(s.totals().energy, s.initial().energy.stored), 0.0, 1e-10);
  EXPECT_NEAR(s.totals().mass.stored / s.initial().mass.stored, 1.0, 1e-13);
}

// A closed box of ideal gas heated in one corner under gravity (a plume, a rising p_0): restored from
// its restart state it continues bit for bit, the thermodynamic pressure and heat capacities included.
TEST(VariableDensity, RestartStateContinuesBitForBit) {
  const std::string text = fmt::format(R"(
[fluid]
gravity_m_s2 = [0.0, -9.81, 0.0]
[fluid.initial]
temperature_K = 300.0
vapour_mass_fraction = 0.01
[fluid.gas]
model = "humid_air"
reference_temperature_K = 300.0
density = "ideal_gas"
[fluid.time]
max_time_step_s = 0.01
[fluid.prescribed]
{region}{grid}{bc})",
                                       fmt::arg("region", testing::region_box({0.0, 0.0, -1.0}, {0.03, 0.03, 1.0},
                                                                              "heat_source_W_m3 = 2e5\nvapour_source_kg_m3_s = 1e-3\n")),
                                       fmt::arg("grid", testing::grid({0.1, 0.1, 0.01}, {10, 10, 1})),
                                       fmt::arg("bc", testing::planar(testing::wall, testing::wall, testing::wall, testing::wall)));
  const auto scene = SceneFile::parse(text);
  FluidSolver straight(scene), first(scene);
  straight.advance(0.0, 0.5);
  straight.advance(0.5, 0.5);
  first.advance(0.0, 0.5);
  FluidSolver resumed(scene);
  resumed.restore(first.restart_state());
  resumed.advance(0.5, 0.5);
  EXPECT_EQ(resumed.state().T, straight.state().T);
  EXPECT_EQ(resumed.state().rho, straight.state().rho);
  EXPECT_EQ(resumed.state().u[1], straight.state().u[1]);
  EXPECT_EQ(resumed.thermodynamic_pressure(), straight.thermodynamic_pressure());
  EXPECT_GT(straight.thermodynamic_pressure(), 101325.0);  // the heat raised it
  double speed = 0.0;
  for (const double v : straight.state().u[1]) speed = std::max(speed, std::abs(v));
  EXPECT_GT(speed, 1e-3);  // and the plume rises
}

// A hot jet (800 K, 20 m/s, through a slot) into a channel of 300 K gas: the density drops by 2.7 at
// the front, which the projection turns into expansion; T stays within its boundary values (the
// scalars see fluxes that satisfy the discrete continuity), the books close.
TEST(VariableDensity, HotJetFrontStaysBoundedAndTheBooksClose) {
  const std::string text = fmt::format(R"(
[fluid]
vapour = false
gravity_m_s2 = [0.0, -9.81, 0.0]
[fluid.initial]
temperature_K = 300.0
[fluid.gas]
model = "humid_air"
reference_temperature_K = 300.0
density = "ideal_gas"
[fluid.numerics]
pressure_tolerance = 1e-12
{grid}{bc}[[fluid.boundaries.patch]]
side = "x_min"
min_m = [0.0, 0.04, -1.0]
max_m = [0.0, 0.06, 1.0]
type = "inlet"
normal_velocity_m_s = 20.0
temperature_K = 800.0
)",
                                       fmt::arg("grid", testing::grid({0.3, 0.1, 0.005}, {60, 20, 1})),
                                       fmt::arg("bc", testing::planar(testing::wall, testing::outlet, testing::wall, testing::wall)));
  FluidSolver s(SceneFile::parse(text));
  for (double t = 0.0; t < 0.02; t += 0.005) s.advance(t, 0.005);
  double lo = 1e9, hi = 0.0, rho_lo = 1e9;
  for_each_cell(s.grid().layout(), [&](int, int, int, std::ptrdiff_t pp) {
    const auto p = static_cast<std::size_t>(pp);
    lo = std::min(lo, s.state().T[p]);
    hi = std::max(hi, s.state().T[p]);
    rho_lo = std::min(rho_lo, s.state().rho[p]);
  });
  EXPECT_GE(lo, 300.0 - 1e-9);
  EXPECT_LE(hi, 800.0 + 1e-9);
  EXPECT_GT(hi, 700.0);  // the jet is in
  EXPECT_LT(rho_lo, 0.5);  // and it is light: 0.44 kg/m3 at 800 K
  EXPECT_NEAR(relative_imbalance(s.totals().energy, s.initial().energy.stored), 0.0, 1e-10);
  EXPECT_NEAR(relative_imbalance(s.totals().mass, s.initial().mass.stored), 0.0, 1e-8);
}

TEST(VariableDensity, ReferenceDensityKeepsTheConstantDensity) {
  FluidSolver s(SceneFile::parse(heated_duct(1e5, 0.0, "reference")));
  s.advance(0.0, 0.5);
  const double rho_ref = s.gas().density();
  for (const double rho : s.state().rho) EXPECT_EQ(rho, rho_ref);
  EXPECT_TRUE(s.state().rho_old.empty());
  EXPECT_TRUE(s.state().rho_buoyancy.empty());
}

}  // namespace
}  // namespace kiln::fluid
