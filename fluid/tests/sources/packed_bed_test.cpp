// Gas through a fixed bed of spheres with prescribed uniform porosity and Ergun drag.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

constexpr double rho = 1.2, mu = 1.8e-5, d_p = 3e-3;

// 1 m long column, bed of porosity eps between x = 0.3 m and 0.7 m, inlet at x_min.
std::string bed_scene(double U, double eps, double bed_from = 0.3, double bed_to = 0.7) {
  return fmt::format(R"(
[fluid]
energy = false
vapour = false
[fluid.grid]
size_m = [1.0, 0.01, 0.01]
cells = [100, 1, 1]
[fluid.gas]
model = "constant"
density_kg_m3 = {rho}
viscosity_Pa_s = {mu}
[fluid.time]
courant = 1.0
[fluid.numerics]
pressure_tolerance = 1e-12
momentum_tolerance = 1e-12
[fluid.prescribed]
porosity = 1.0
[[fluid.prescribed.region]]
shape = "box"
min_m = [{a}, -1.0, -1.0]
max_m = [{b}, 1.0, 1.0]
porosity = {eps}
[fluid.prescribed.drag]
model = "ergun"
particle_diameter_m = {d}
[fluid.boundaries]
x_min = {{ type = "inlet", normal_velocity_m_s = {U} }}
x_max = {{ type = "outlet" }}
y_min = {{ type = "symmetry" }}
y_max = {{ type = "symmetry" }}
z_min = {{ type = "symmetry" }}
z_max = {{ type = "symmetry" }}
)",
                     fmt::arg("rho", rho), fmt::arg("mu", mu), fmt::arg("a", bed_from), fmt::arg("b", bed_to),
                     fmt::arg("eps", eps), fmt::arg("d", d_p), fmt::arg("U", U));
}

// Ergun, Chem. Eng. Prog. 48 (1952) 89: pressure drop per length of a packed bed at superficial
// velocity U: 150 mu (1-eps)^2 U / (eps^3 d^2) + 1.75 (1-eps) rho U^2 / (eps^3 d).
double ergun_gradient(double U, double eps) {
  return 150.0 * mu * (1 - eps) * (1 - eps) * U / (eps * eps * eps * d_p * d_p) +
         1.75 * (1 - eps) * rho * U * U / (eps * eps * eps * d_p);
}

TEST(PackedBed, PressureDropMatchesErgunAcrossSuperficialVelocities) {
  double worst = 0.0;
  for (const double U : {0.01, 0.1, 0.5, 1.0, 2.0}) {
    for (const double eps : {0.4, 0.6}) {
      FluidSolver s(SceneFile::parse(bed_scene(U, eps)));
      s.advance(0.0, 2.0);
      const auto f = s.gas_fields();
      // cells 40 and 60 (centres 0.405 and 0.605 m) lie well inside the bed
      const double dpdx = (f.gas_pressure()[60] - f.gas_pressure()[40]) / 0.2;
      EXPECT_NEAR(-dpdx / ergun_gradient(U, eps), 1.0, 1e-6) << "U = " << U << " eps = " << eps;
      worst = std::max(worst, std::abs(-dpdx / ergun_gradient(U, eps) - 1.0));
      // continuity: interstitial velocity U/eps inside the bed, U outside
      EXPECT_NEAR(f.gas_velocity()[3 * 50], U / eps, 1e-9 * U);
      EXPECT_NEAR(f.gas_velocity()[3 * 90], U, 1e-9 * U);
    }
  }
  std::printf("Ergun: largest relative deviation of the pressure gradient %.2e\n", worst);
}

TEST(PackedBed, PorosityStepFromBedToFreeGasIsStableAndConservesMass) {
  // bed of porosity 0.4 from x = 0.25 m that ends abruptly at x = 0.5 m (steps 1 -> 0.4 -> 1) at a
  // high inlet speed
  FluidSolver s(SceneFile::parse(bed_scene(2.0, 0.4, 0.25, 0.5)));
  s.advance(0.0, 1.0);
  const auto& tot = s.totals();
  EXPECT_GT(tot.mass.in, 0.0);
  EXPECT_NEAR(tot.mass.out / tot.mass.in, 1.0, 1e-9);
  EXPECT_NEAR(tot.mass.imbalance(s.initial().mass.stored) / tot.mass.in, 0.0, 1e-9);
  // every face carries the inlet mass flow rho U A (superficial velocity U = 2 m/s throughout)
  const auto& st = s.state();
  const auto& l = s.grid().layout();
  for (int i = 0; i <= 100; ++i)
    EXPECT_NEAR(st.flux[0][static_cast<std::size_t>(l.at(i, 0, 0))] / (rho * 2.0 * 1e-4), 1.0, 1e-9) << "face " << i;
  // interstitial velocity U/eps in the cells away from the steps
  const auto f = s.gas_fields();
  for (int i = 0; i < 100; ++i) {
    EXPECT_TRUE(std::isfinite(f.gas_pressure()[static_cast<std::size_t>(i)]));
    if (i == 24 || i == 25 || i == 49 || i == 50) continue;  // cells whose faces see both porosities
    const double expect = (i >= 25 && i < 50) ? 2.0 / 0.4 : 2.0;
    EXPECT_NEAR(f.gas_velocity()[3 * static_cast<std::size_t>(i)], expect, 1e-8) << "cell " << i;
  }
}

TEST(PackedBed, PorosityChangingInTimeKeepsTheMassLedgerClosed) {
  // the solid fraction of the bed region falls from 0.6 to 0 within one window (a bed that
  // empties): the displaced volume leaves through the outlet, d(gas mass) = in - out
  FluidSolver s(SceneFile::parse(bed_scene(0.5, 0.4)));
  s.advance(0.0, 0.5);
  const std::size_t n = s.cells().cell_count();
  std::vector<double> solid(n, 0.0);
  ParticleSources sources;
  sources[bridge::FieldId::solid_volume_fraction] = solid;
  s.set_particle_sources(sources);
  s.advance(s.time(), 0.5);
  s.advance(s.time(), 0.5);
  const auto& tot = s.totals();
  const double stored_change = tot.mass.stored - s.initial().mass.stored;
  EXPECT_NEAR(stored_change, 0.4 * 0.6 * 1e-4 * rho, 1e-12);  // bed volume 0.4 x 1e-4 m^3 gains 0.6 of gas
  EXPECT_NEAR(tot.mass.imbalance(s.initial().mass.stored) / tot.mass.in, 0.0, 1e-9);
  const auto f = s.gas_fields();
  EXPECT_NEAR(f.gas_velocity()[3 * 50], 0.5, 1e-8);  // now a free column
}

}  // namespace
}  // namespace kiln::fluid
