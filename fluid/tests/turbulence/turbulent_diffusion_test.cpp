// Turbulent heat and vapour diffusion (Reynolds analogy): a sine mode of T and Y in a periodic box of
// gas at rest decays at the rate of the effective diffusivities, k_eff = k + c_p mu_t / Pr_t and
// rho D_eff = rho D + mu_t / Sc_t.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <utility>

#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

// Gas at rest, rho = 1, c_p = 1000, k = 0.026, D = 2.5e-5: the molecular parts are 2 % of the
// turbulent ones for mu_t = 1e-3 Pa s, so ignoring mu_t would be off by a factor of about 50.
constexpr double L = 0.1, rho = 1.0, cp = 1000.0, k_mol = 0.026, D_mol = 2.5e-5, mu_t = 1e-3;
constexpr double T0 = 300.0, AT = 5.0, Y0 = 0.01, AY = 0.005, t_end = 0.2;
constexpr int n = 64;

std::string scene(const std::string& turbulence) {
  return fmt::format(R"(
[fluid]
[fluid.initial]
temperature_K = {T0}
vapour_mass_fraction = {Y0}
[fluid.grid]
size_m = [{L}, 0.01, 0.01]
cells = [{n}, 1, 1]
[fluid.gas]
model = "constant"
density_kg_m3 = {rho}
viscosity_Pa_s = 1.8e-5
heat_capacity_J_kgK = {cp}
conductivity_W_mK = {k}
vapour_diffusivity_m2_s = {D}
[fluid.time]
time_step_s = 0.01
{bc}{turb}
)",
                     fmt::arg("T0", T0), fmt::arg("Y0", Y0), fmt::arg("L", L), fmt::arg("n", n), fmt::arg("rho", rho),
                     fmt::arg("cp", cp), fmt::arg("k", k_mol), fmt::arg("D", D_mol), fmt::arg("turb", turbulence),
                     fmt::arg("bc", testing::periodic_x_line_boundaries));
}

std::string eddy_table(double pr_t, double sc_t) {
  return fmt::format("[fluid.turbulence]\nmodel = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = {}\n"
                     "turbulent_prandtl = {}\nturbulent_schmidt = {}\n",
                     mu_t, pr_t, sc_t);
}

struct DecayRates {
  double T, Y;  // 1/s
};

// Amplitude of the sin(2 pi x / L) mode: its projection on the cell centres (exact for a pure mode).
double amplitude(std::span<const double> f, double mean) {
  double a = 0.0;
  for (int i = 0; i < n; ++i) a += (f[static_cast<std::size_t>(i)] - mean) * std::sin(2 * std::numbers::pi * (i + 0.5) / n);
  return 2.0 * a / n;
}

DecayRates measured_rates(const std::string& text) {
  FluidSolver s(SceneFile::parse(text));
  auto& st = s.state();
  for_each_cell(s.grid().layout(), [&](int i, int, int, std::ptrdiff_t p) {
    const double m = std::sin(2 * std::numbers::pi * (i + 0.5) / n);
    st.T[static_cast<std::size_t>(p)] = T0 + AT * m;
    st.Y[static_cast<std::size_t>(p)] = Y0 + AY * m;
  });
  s.state_changed();
  s.advance(0.0, t_end);
  const auto f = s.gas_fields();
  return {-std::log(amplitude(f.gas_temperature(), T0) / AT) / t_end,
          -std::log(amplitude(f.vapour_mass_fraction(), Y0) / AY) / t_end};
}

// Closed form: phi = A sin(kx) exp(-a k^2 t) solves phi_t = a phi_xx (Crank 1975, ch. 4), with
// a = k_eff / (rho c_p) for T and a = D_eff for Y. The cell-centred scheme decays the mode at
// a k^2 (1 - (k h)^2 / 12 + ...), 0.08 % slower here (measured 0.0804 %); Heun's substeps add less.
DecayRates closed_form(double pr_t, double sc_t) {
  const double wk = 2 * std::numbers::pi / L;
  return {(k_mol + cp * mu_t / pr_t) / (rho * cp) * wk * wk, (rho * D_mol + mu_t / sc_t) / rho * wk * wk};
}

TEST(TurbulentDiffusion, SineModeDecaysWithTheTurbulentPrandtlAndSchmidtNumbers) {
  for (const auto& [pr_t, sc_t] : {std::pair{0.85, 0.7}, std::pair{0.4, 1.3}}) {
    const DecayRates got = measured_rates(scene(eddy_table(pr_t, sc_t)));
    const DecayRates want = closed_form(pr_t, sc_t);
    EXPECT_NEAR(got.T / want.T, 1.0, 1.5e-3) << "Pr_t " << pr_t;
    EXPECT_NEAR(got.Y / want.Y, 1.0, 1.5e-3) << "Sc_t " << sc_t;
  }
}

TEST(TurbulentDiffusion, DefaultsArePrandtl085AndSchmidt07) {
  const std::string table = fmt::format("[fluid.turbulence]\nmodel = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = {}\n", mu_t);
  const DecayRates got = measured_rates(scene(table));
  const DecayRates want = closed_form(0.85, 0.7);
  EXPECT_NEAR(got.T / want.T, 1.0, 1.5e-3);
  EXPECT_NEAR(got.Y / want.Y, 1.0, 1.5e-3);
}

TEST(TurbulentDiffusion, LaminarSceneKeepsTheMolecularDiffusivities) {
  // no [fluid.turbulence]: a = k / (rho c_p) and D (mu_t = 0 in the closed form)
  const DecayRates got = measured_rates(scene(""));
  const double wk = 2 * std::numbers::pi / L;
  EXPECT_NEAR(got.T / (k_mol / (rho * cp) * wk * wk), 1.0, 1.5e-3);
  EXPECT_NEAR(got.Y / (D_mol * wk * wk), 1.0, 1.5e-3);
}

// mu_eff = mu + mu_t in every cell of the padded arrays, ghost planes included, after many steps (the
// ghost planes once gained mu_t on every step because only the active planes were reset).
TEST(TurbulentDiffusion, EffectiveViscosityIsMolecularPlusEddyEverywhere) {
  FluidSolver s(SceneFile::parse(scene(eddy_table(0.85, 0.7))));
  s.advance(0.0, t_end);
  const auto& st = std::as_const(s).state();
  ASSERT_EQ(st.mu_eff.size(), st.mu.size());
  for (std::size_t p = 0; p < st.mu.size(); ++p) ASSERT_NEAR(st.mu_eff[p] - st.mu[p], mu_t, 1e-15) << "cell " << p;
}

TEST(TurbulentDiffusion, NonPositivePrandtlOrSchmidtIsASceneError) {
  EXPECT_THROW(FluidSolver(SceneFile::parse(scene(eddy_table(0.0, 0.7)))), SceneError);
  EXPECT_THROW(FluidSolver(SceneFile::parse(scene(eddy_table(0.85, -1.0)))), SceneError);
}

}  // namespace
}  // namespace kiln::fluid
