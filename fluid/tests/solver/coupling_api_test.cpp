// The coupling API: sources by canonical name, semi-implicit drag, hydrostatics in the returned fields.
#include <gtest/gtest.h>

#include <cmath>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

// A periodic box of gas (no walls): with a drag coefficient beta and the explicit part beta v_p of
// particles moving at v_p, eps rho du/dt = -beta (u - v_p), so u - v_p decays as exp(-beta t / (eps rho)).
std::string periodic_box(const char* extra = "") {
  return fmt::format(R"({flow}{extra}
[fluid.grid]
size_m = [0.1, 0.1, 0.1]
cells = [4, 4, 4]
{gas}[fluid.time]
time_step_s = 1e-4
max_courant = 100.0
{bc})",
                     fmt::arg("flow", testing::flow_only), fmt::arg("extra", extra),
                     fmt::arg("gas", testing::constant_gas(1.2, 1.8e-5)), fmt::arg("bc", testing::all_sides(testing::periodic)));
}

TEST(CouplingApi, SemiImplicitDragRelaxesGasToParticleVelocity) {
  FluidSolver s(SceneFile::parse(periodic_box()));
  const std::size_t n = s.cells().cell_count();
  const double eps = 0.5, rho = 1.2, beta = 600.0;  // relaxation time eps rho/beta = 1e-3 s = 10 steps
  const std::array<double, 3> vp{2.0, -1.0, 0.5};
  std::vector<double> solid(n, 1.0 - eps), b(n, beta), f(3 * n);
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t d = 0; d < 3; ++d) f[3 * c + d] = beta * vp[d];
  ParticleSources sources;
  sources[bridge::FieldId::solid_volume_fraction] = solid;
  sources[bridge::FieldId::drag_coefficient] = b;
  sources[bridge::FieldId::drag_momentum_explicit] = f;
  s.set_particle_sources(sources);
  s.advance(0.0, 1e-6);  // porosity ramps within this short window; the gas is still at rest
  s.advance(s.time(), 2e-3);
  const auto g = s.gas_fields();
  // oracle: u(t) = v_p (1 - exp(-beta t/(eps rho))); backward Euler with dt = tau/10 lags by ~5 %
  const double t = s.time();
  for (std::size_t d = 0; d < 3; ++d) {
    const double exact = vp[d] * (1.0 - std::exp(-beta * t / (eps * rho)));
    EXPECT_NEAR(g.gas_velocity()[d], exact, 0.06 * std::abs(vp[d])) << d;
  }
}

TEST(CouplingApi, DenseBedDragIsStableAtAStepFarBeyondItsRelaxationTime) {
  FluidSolver s(SceneFile::parse(periodic_box()));
  const std::size_t n = s.cells().cell_count();
  // beta dt/(eps rho) = 1e4: an explicit drag would blow up in one step
  std::vector<double> b(n, 6.0e7), f(3 * n, 0.0);
  for (std::size_t c = 0; c < n; ++c) f[3 * c] = 6.0e7 * 1.5;  // particles at 1.5 m/s in x
  s.set_particle_source("drag_coefficient", b);
  s.set_particle_source("drag_momentum_explicit", f);
  double prev = 0.0;
  for (int k = 0; k < 5; ++k) {
    s.advance(s.time(), 1e-4);
    const double u = s.gas_fields().gas_velocity()[0];
    EXPECT_GE(u, prev - 1e-12);  // monotone approach, no overshoot
    EXPECT_LE(u, 1.5 + 1e-9);
    prev = u;
  }
  EXPECT_NEAR(prev, 1.5, 1e-6);
}

TEST(CouplingApi, UnknownFieldOrWrongSizeIsRejected) {
  FluidSolver s(SceneFile::parse(periodic_box()));
  std::vector<double> v(7, 0.0);
  EXPECT_THROW(s.set_particle_source("heat_sauce", v), FluidError);
  EXPECT_THROW(s.set_particle_source("heat_source", v), FluidError);
  std::vector<double> bad(s.cells().cell_count(), 1.0);
  EXPECT_THROW(s.set_particle_source("solid_volume_fraction", bad), FluidError);  // no gas left
  EXPECT_EQ(s.gas_fields().field("gas_temperature").size(), s.cells().cell_count());
  EXPECT_EQ(s.gas_fields().field("gas_velocity").size(), 3 * s.cells().cell_count());
  EXPECT_TRUE(s.gas_fields().field("nonsense").empty());
}

// Gas at rest under gravity with a pressure outlet on a vertical side: hydrostatic
// p = p_out - rho g (y - y0), dp/dy = -rho g, and no flow (a uniform-pressure vertical outlet
// would pump gas through the domain).
TEST(CouplingApi, GasAtRestIsHydrostaticWithAVerticalOutlet) {
  const std::string text = std::string(testing::flow_only) + R"(gravity_m_s2 = [0.0, -9.81, 0.0]
[fluid.grid]
size_m = [1.0, 2.0, 0.1]
cells = [8, 16, 1]
)" + testing::constant_gas(1.2, 1.8e-5) +
                           testing::planar(testing::wall, R"(type = "outlet", pressure_Pa = 100000.0)", testing::wall, testing::wall);
  FluidSolver s(SceneFile::parse(text));
  s.advance(0.0, 1.0);
  const auto g = s.gas_fields();
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 8; ++i) {
      const auto c = static_cast<std::size_t>(i + 8 * j);
      const double y = (j + 0.5) * 2.0 / 16;
      EXPECT_NEAR(g.gas_pressure()[c], 100000.0 - 1.2 * 9.81 * y, 1e-6);
      EXPECT_NEAR(g.gas_pressure_gradient()[3 * c + 1], -1.2 * 9.81, 1e-6);
      EXPECT_NEAR(g.gas_velocity()[3 * c + 1], 0.0, 1e-9);
    }
}

}  // namespace
}  // namespace kiln::fluid
