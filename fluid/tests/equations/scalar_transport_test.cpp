// One-dimensional advection-diffusion of the gas temperature and vapour mass fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

// A Gaussian pulse phi = A s0/s(t) exp(-(x - x0 - U t)^2 / (2 s(t)^2)), s(t)^2 = s0^2 + 2 a t, is
// the exact solution of phi_t + U phi_x = a phi_xx on the line (Crank, The Mathematics of
// Diffusion, 2nd ed., eq. 2.6 shifted with the flow); the periodic images are below 1e-20 here.
constexpr double U = 1.0, a = 2e-3, s0 = 0.04, x0 = 0.3, t_end = 0.4, A = 50.0, T0 = 300.0, Y0 = 0.01, AY = 0.02;

double pulse(double x, double t) {
  const double s2 = s0 * s0 + 2 * a * t;
  const double dx = x - x0 - U * t;
  return std::sqrt(s0 * s0 / s2) * std::exp(-dx * dx / (2 * s2));
}

std::string scene(int n) {
  // rho = 1, c_p = 1000: conductivity a rho c_p gives thermal diffusivity a; D = a for the vapour
  return fmt::format(R"(
[fluid]
[fluid.initial]
velocity_m_s = [{U}, 0.0, 0.0]
temperature_K = {T0}
vapour_mass_fraction = {Y0}
[fluid.grid]
size_m = [1.0, 0.01, 0.01]
cells = [{n}, 1, 1]
[fluid.gas]
model = "constant"
density_kg_m3 = 1.0
viscosity_Pa_s = 1e-5
heat_capacity_J_kgK = 1000.0
conductivity_W_mK = {k}
vapour_diffusivity_m2_s = {a}
[fluid.time]
time_step_s = {dt}
{bc})",
                     fmt::arg("U", U), fmt::arg("T0", T0), fmt::arg("Y0", Y0), fmt::arg("n", n),
                     fmt::arg("k", a * 1000.0), fmt::arg("a", a), fmt::arg("dt", 0.5 / n),
                     fmt::arg("bc", testing::periodic_x_line_boundaries));
}

struct Errors {
  double T, Y;
  double T_min, T_max, Y_min, Y_max;
};

Errors run(int n) {
  FluidSolver s(SceneFile::parse(scene(n)));
  auto& st = s.state();
  const auto& l = s.grid().layout();
  for_each_cell(l, [&](int i, int, int, std::ptrdiff_t p) {
    const double x = (i + 0.5) / n;
    st.T[static_cast<std::size_t>(p)] = T0 + A * pulse(x, 0.0);
    st.Y[static_cast<std::size_t>(p)] = Y0 + AY * pulse(x, 0.0);
  });
  s.state_changed();
  s.advance(0.0, t_end);
  const auto f = s.gas_fields();
  Errors e{0, 0, 1e9, -1e9, 1e9, -1e9};
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n;
    const auto c = static_cast<std::size_t>(i);
    e.T = std::max(e.T, std::abs(f.gas_temperature()[c] - (T0 + A * pulse(x, t_end))) / A);
    e.Y = std::max(e.Y, std::abs(f.vapour_mass_fraction()[c] - (Y0 + AY * pulse(x, t_end))) / AY);
    e.T_min = std::min(e.T_min, f.gas_temperature()[c]);
    e.T_max = std::max(e.T_max, f.gas_temperature()[c]);
    e.Y_min = std::min(e.Y_min, f.vapour_mass_fraction()[c]);
    e.Y_max = std::max(e.Y_max, f.vapour_mass_fraction()[c]);
  }
  return e;
}

TEST(ScalarTransport, GaussianPulseAdvectsAndDiffusesAsTheAnalyticalSolution) {
  const Errors coarse = run(200), fine = run(400);
  // errors relative to the pulse amplitude
  EXPECT_LT(fine.T, 0.02);
  EXPECT_LT(fine.Y, 0.02);
  EXPECT_LT(fine.T, 0.5 * coarse.T);  // better than first order (limiter clips the crest)
  EXPECT_LT(fine.Y, 0.5 * coarse.Y);
  // bounded: never outside the initial range
  EXPECT_GE(fine.T_min, T0 - 1e-9);
  EXPECT_LE(fine.T_max, T0 + A + 1e-9);
  EXPECT_GE(fine.Y_min, Y0 - 1e-12);
  EXPECT_LE(fine.Y_max, Y0 + AY + 1e-12);
}

TEST(ScalarTransport, SharpFrontStaysWithinItsBounds) {
  // a square wave in T and Y (0 and 1 for Y: the physical limits) advected at Courant number 0.5
  FluidSolver s(SceneFile::parse(scene(100)));
  auto& st = s.state();
  for_each_cell(s.grid().layout(), [&](int i, int, int, std::ptrdiff_t p) {
    const bool in = i >= 20 && i < 40;
    st.T[static_cast<std::size_t>(p)] = in ? 800.0 : 300.0;
    st.Y[static_cast<std::size_t>(p)] = in ? 1.0 : 0.0;
  });
  s.state_changed();
  s.advance(0.0, 0.7);
  const auto f = s.gas_fields();
  for (std::size_t c = 0; c < 100; ++c) {
    EXPECT_GE(f.gas_temperature()[c], 300.0 - 1e-9);
    EXPECT_LE(f.gas_temperature()[c], 800.0 + 1e-9);
    EXPECT_GE(f.vapour_mass_fraction()[c], 0.0);
    EXPECT_LE(f.vapour_mass_fraction()[c], 1.0 + 1e-12);
  }
}

}  // namespace
}  // namespace kiln::fluid
