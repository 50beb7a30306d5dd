// Fully developed laminar channel and duct flow driven by a uniform body force G = rho g_x,
// periodic along the flow: velocity profiles against the analytical solutions and their
// second-order convergence under grid refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

using std::numbers::pi;

std::string channel_scene(int ny, int nz, const char* z_type) {
  const std::string z = fmt::format(R"(type = "{}")", z_type);
  return fmt::format(R"({flow}gravity_m_s2 = [8.0, 0.0, 0.0]
[fluid.grid]
size_m = [0.1, 1.0, 1.0]
cells = [1, {ny}, {nz}]
{gas}[fluid.time]
time_step_s = 1.0
max_courant = 100.0
[fluid.numerics]
momentum_solver = "bicgstab"
momentum_tolerance = 1e-12
pressure_tolerance = 1e-12
{bc})",
                     fmt::arg("flow", testing::flow_only), fmt::arg("ny", ny), fmt::arg("nz", nz),
                     fmt::arg("gas", testing::constant_gas(1.0, 1.0)),
                     fmt::arg("bc", testing::boundaries({testing::periodic, testing::periodic, testing::wall, testing::wall, z, z})));
}

// Plane Poiseuille flow between walls at y = 0 and y = H = 1: u = G/(2 mu) y (H - y)
// (e.g. White, Viscous Fluid Flow, 3rd ed., eq. 3-34), with G = rho g = 8, mu = 1: u_max = 1.
double poiseuille_error(int n) {
  FluidSolver s(SceneFile::parse(channel_scene(n, 1, "symmetry")));
  s.advance(0.0, 30.0);  // 30 viscous-time steps of backward Euler: converged to round-off
  const auto f = s.gas_fields();
  double err = 0.0;
  for (int j = 0; j < n; ++j) {
    const double y = (j + 0.5) / n;
    err = std::max(err, std::abs(f.gas_velocity()[3 * static_cast<std::size_t>(j)] - 4.0 * y * (1.0 - y)));
  }
  return err;
}

TEST(ChannelFlow, PlanePoiseuilleProfileConvergesAtSecondOrder) {
  const double e8 = poiseuille_error(8), e16 = poiseuille_error(16), e32 = poiseuille_error(32);
  std::printf("Poiseuille max error 8/16/32 cells: %.3e %.3e %.3e, orders %.3f %.3f\n", e8, e16, e32, std::log2(e8 / e16),
              std::log2(e16 / e32));
  EXPECT_LT(e32, 2e-3);  // of u_max = 1
  EXPECT_NEAR(std::log2(e8 / e16), 2.0, 0.15);
  EXPECT_NEAR(std::log2(e16 / e32), 2.0, 0.15);
}

// Rectangular duct |y'| < a, |z'| < b (here a = b = 1/2), White, Viscous Fluid Flow, 3rd ed.,
// eq. 3-48: u = 16 a^2 G/(mu pi^3) sum_{i odd} (-1)^((i-1)/2) [1 - cosh(i pi z'/2a)/cosh(i pi b/2a)]
// cos(i pi y'/2a)/i^3.
double duct_exact(double y, double z) {
  const double a = 0.5, b = 0.5, G = 8.0;
  const double yp = y - 0.5, zp = z - 0.5;
  double sum = 0.0;
  for (int i = 1; i < 200; i += 2) {
    const double sign = ((i - 1) / 2) % 2 == 0 ? 1.0 : -1.0;
    sum += sign * (1.0 - std::cosh(i * pi * zp / (2 * a)) / std::cosh(i * pi * b / (2 * a))) * std::cos(i * pi * yp / (2 * a)) /
           (i * i * i);
  }
  return 16.0 * a * a * G / (pi * pi * pi) * sum;
}

double duct_error(int n) {
  FluidSolver s(SceneFile::parse(channel_scene(n, n, "wall")));
  s.advance(0.0, 30.0);
  const auto f = s.gas_fields();
  double err = 0.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const auto c = static_cast<std::size_t>(j + n * k);
      err = std::max(err, std::abs(f.gas_velocity()[3 * c] - duct_exact((j + 0.5) / n, (k + 0.5) / n)));
    }
  return err;
}

TEST(ChannelFlow, SquareDuctProfileConvergesAtSecondOrder) {
  // the series itself: centre velocity of a square duct is 0.2947 G a^2/mu (White, Table 3-2 ratio
  // u_max/(G a^2/mu) = 0.2947 for b/a = 1)
  EXPECT_NEAR(duct_exact(0.5, 0.5), 0.2947 * 8.0 * 0.25, 1e-3);
  const double e8 = duct_error(8), e16 = duct_error(16), e32 = duct_error(32);
  std::printf("square duct max error 8/16/32 cells: %.3e %.3e %.3e, orders %.3f %.3f\n", e8, e16, e32, std::log2(e8 / e16),
              std::log2(e16 / e32));
  EXPECT_LT(e32, 1e-3);
  EXPECT_NEAR(std::log2(e8 / e16), 2.0, 0.2);
  EXPECT_NEAR(std::log2(e16 / e32), 2.0, 0.2);
}

}  // namespace
}  // namespace kiln::fluid
