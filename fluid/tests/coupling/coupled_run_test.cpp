// kiln-fluid's coupled run against a scripted controller on the test's thread, over a real ipc
// socket, with sources whose effect is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "kiln/bridge/scene_settings.hpp"
#include "kiln/io/hdf5.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/testing/process.hpp"
#include "support/cases.hpp"
#include "support/scripted_controller.hpp"

namespace kiln::fluid {
namespace {

using kiln::testing::TempDir;
using testing::drive;
using testing::fill;
using testing::read_csv;

constexpr double rho = 1.2, cp = 1006.0, V_box = 1e-3;  // kg/m3, J/(kg K), m3
// q_v: vapour of 2.5 MJ/kg (relative to liquid water at 298.15 K, as the particles send it)
constexpr double phi = 0.4, q = 6000.0, S_v = 0.003, q_v = 2.5e6 * S_v;  // 1, W/m3, kg/(m3 s), W/m3

struct Box {
  TempDir dir;
  std::filesystem::path scene;
  explicit Box(std::string_view scheme) : scene(testing::write_scene(dir.path(), testing::closed_box_scene(scheme))) {}
  bridge::Controller controller() const {
    return bridge::Controller(bridge::controller_settings_from_scene(SceneFile::load(scene), dir.path()));
  }
};

void uniform_heat_and_vapour(int k, const bridge::Fields*, bridge::Outbox& out) {
  fill(out, "solid_volume_fraction", phi);
  const bool initial_estimate = k < 0;  // parallel: the first window's sources are an estimate
  fill(out, "heat_source", initial_estimate ? 0.0 : q);
  fill(out, "vapour_source", initial_estimate ? 0.0 : S_v);
  fill(out, "vapour_enthalpy_source", initial_estimate ? 0.0 : q_v);
}

// Oracle: still gas, uniform sources: d(eps rho c_p T)/dt = q + q_v - L(298.15 K) S_v (the vapour
// keeps its latent heat, docs/fluid.md) and d(eps rho Y)/dt = S_v, so T and Y rise linearly; the
// stored energy (with the vapour's latent heat) and vapour rise by exactly the integrated sources.
// kiln::water::latent_heat itself is checked against IAPWS-95 in the property and GasEnergy tests.
void expect_linear_rise(std::string_view scheme) {
  Box box(scheme);
  auto controller = box.controller();
  testing::FluidThread fluid(box.scene, box.dir.path());
  controller.accept(testing::particle_like_offer(false, true, true));
  const int lag = scheme == "parallel" ? 1 : 0;
  const double dT = 0.1, eps = 1.0 - phi;
  const double sensible = q + q_v - water::latent_heat(298.15) * S_v;  // W/m3 into the temperature
  double worst_T = 0, worst_Y = 0;
  testing::Script s{5, dT, uniform_heat_and_vapour, [&](int k, const bridge::Fields& gas) {
                      const double t_applied = std::max(0, k - lag) * dT;
                      const double T = 300.0 + sensible * t_applied / (eps * rho * cp);
                      const double Y = 0.01 + S_v * t_applied / (eps * rho);
                      for (double v : gas["gas_temperature"].values()) worst_T = std::max(worst_T, std::abs(v - T));
                      for (double v : gas["vapour_mass_fraction"].values()) worst_Y = std::max(worst_Y, std::abs(v - Y));
                    }};
  drive(controller, s);
  ASSERT_EQ(fluid.join(), 0) << fluid.error();
  std::printf("closed box (%s): max |T - oracle| %.2e K, max |Y - oracle| %.2e\n", std::string(scheme).c_str(), worst_T,
              worst_Y);
  EXPECT_LT(worst_T, 1e-9);
  EXPECT_LT(worst_Y, 1e-12);

  const auto b = read_csv(box.dir.path() / "balance.csv");
  ASSERT_EQ(b.rows.size(), 6u);  // t = 0 and five windows
  const std::size_t last = 5;
  const double t_applied = (5 - lag) * dT;
  const double heat = q * V_box * t_applied, enthalpy = q_v * V_box * t_applied, vapour = S_v * V_box * t_applied;
  EXPECT_NEAR(b.at(last, "heat_received_J"), heat, 1e-12 * heat);
  EXPECT_NEAR(b.at(last, "vapour_enthalpy_received_J"), enthalpy, 1e-12 * enthalpy);
  EXPECT_NEAR(b.at(last, "vapour_received_kg"), vapour, 1e-12 * vapour);
  EXPECT_NEAR(b.at(last, "solid_volume_time_received_m3s"), phi * V_box * 5 * dT, 1e-15);
  EXPECT_NEAR(b.at(last, "energy_stored_J") - b.at(0, "energy_stored_J"), heat + enthalpy, 1e-10 * (heat + enthalpy));
  EXPECT_NEAR(b.at(last, "vapour_stored_kg") - b.at(0, "vapour_stored_kg"), vapour, 1e-10 * vapour);
  EXPECT_NEAR(b.at(0, "mass_stored_kg"), eps * rho * V_box, 1e-15);  // the particles are there at t = 0
  EXPECT_NEAR(b.at(last, "energy_imbalance_J"), 0.0, 1e-10 * (heat + enthalpy));
  EXPECT_NEAR(b.at(last, "vapour_imbalance_kg"), 0.0, 1e-10 * vapour);
  EXPECT_EQ(b.at(last, "time_s"), 0.5);
  EXPECT_EQ(h5::File::open_read(box.dir.path() / "fields.h5").root().int_attribute("vapour_solved"), 1);

  // snapshots at t = 0, 0.2, 0.4 and the last state 0.5
  auto f = h5::File::open_read(box.dir.path() / "fields.h5");
  const auto T = f.root().open_group("step_000003").read_doubles("gas_temperature");
  EXPECT_NEAR(T[0], 300.0 + sensible * t_applied / (eps * rho * cp), 1e-9);
  const auto e = f.root().open_group("step_000000").read_doubles("gas_volume_fraction");
  EXPECT_NEAR(e[0], eps, 1e-15);
}

TEST(CoupledRun, ClosedBoxStoresExactlyTheIntegratedHeatAndVapourSerial) { expect_linear_rise("serial"); }
TEST(CoupledRun, ClosedBoxStoresExactlyTheIntegratedHeatAndVapourParallel) { expect_linear_rise("parallel"); }

TEST(CoupledRun, HeatOnlySceneExchangesNoVapourField) {
  Box box("serial");
  auto controller = box.controller();
  testing::FluidThread fluid(box.scene, box.dir.path());
  controller.accept(testing::particle_like_offer(false, true, false));
  const auto& schema = controller.schema();
  std::vector<std::string> to_fluid, to_particles;
  for (const auto& f : schema.controller_writes) to_fluid.push_back(f.name);
  for (const auto& f : schema.fluid_writes) to_particles.push_back(f.name);
  EXPECT_EQ(to_fluid, (std::vector<std::string>{"solid_volume_fraction", "heat_source"}));
  EXPECT_EQ(to_particles, (std::vector<std::string>{"gas_velocity", "gas_temperature", "gas_pressure"}));
  drive(controller, {2, 0.1, uniform_heat_and_vapour, {}});
  ASSERT_EQ(fluid.join(), 0) << fluid.error();
  const auto b = read_csv(box.dir.path() / "balance.csv");
  EXPECT_EQ(b.at(2, "vapour_received_kg"), 0.0);
  EXPECT_NEAR(b.at(2, "vapour_stored_kg"), b.at(0, "vapour_stored_kg"), 1e-18);
  EXPECT_NEAR(b.at(2, "heat_received_J"), q * V_box * 0.2, 1e-12);
  // ... and the fluid solved no vapour equation for it (with drying it does: expect_linear_rise).
  EXPECT_EQ(h5::File::open_read(box.dir.path() / "fields.h5").root().int_attribute("vapour_solved"), 0);
}

// A 0.5 m column of 20 cells, inlet at the bottom, outlet at the top, no walls (symmetry sides),
// no gravity. Uniform solid fraction, drag coefficient beta and explicit force f: the steady
// momentum balance 0 = -eps dp/dz + f - beta u gives dp/dz = (f - beta u)/eps, with the
// interstitial velocity u equal to the inlet's (uniform eps).
TEST(CoupledRun, UniformBedPressureGradientIsAnalytical) {
  TempDir dir;
  const auto scene = testing::write_scene(dir.path(), R"(
[run]
mode = "coupled"
end_time_s = 0.3
)" + std::string(testing::flow_only) + R"([fluid.grid]
size_m = [0.05, 0.05, 0.5]
cells = [1, 1, 20]
)" + testing::constant_gas(1.2, 1.8e-5) +
      testing::through_z(R"(type = "inlet", normal_velocity_m_s = 0.2)", R"(type = "outlet", pressure_Pa = 101325.0)"));
  bridge::Controller controller(bridge::controller_settings_from_scene(SceneFile::load(scene), dir.path()));
  testing::FluidThread fluid(scene, dir.path());
  auto offer = testing::particle_like_offer(true, false, false);
  offer.reads.push_back({bridge::catalogue_field("gas_pressure_gradient"), bridge::Need::required});
  offer.reads.push_back({bridge::catalogue_field("gas_pressure"), bridge::Need::required});
  controller.accept(offer);
  constexpr double eps = 0.6, beta = 2000.0, f_z = 100.0, u = 0.2, L = 0.5, dz = 0.025;
  const double dpdz = (f_z - beta * u) / eps;  // -500 Pa/m
  double worst_grad = 0, worst_p = 0, worst_u = 0;
  auto sources = [&](int, const bridge::Fields*, bridge::Outbox& out) {
    fill(out, "solid_volume_fraction", 1.0 - eps);
    fill(out, "drag_coefficient", beta);
    auto f = out["drag_momentum_explicit"];
    for (std::size_t c = 0; c < 20; ++c) f[3 * c] = 0.0, f[3 * c + 1] = 0.0, f[3 * c + 2] = f_z;
  };
  auto observe = [&](int k, const bridge::Fields& gas) {
    // from the second step on u^n = u^{n+1}, so the discrete balance is the steady one; the third
    // leaves the pressure solver's tolerance of the first change behind
    if (k < 3) return;
    const auto g = gas["gas_pressure_gradient"].values();
    const auto p = gas["gas_pressure"].values();
    const auto v = gas["gas_velocity"].values();
    for (std::size_t c = 0; c < 20; ++c) {
      const double z = (static_cast<double>(c) + 0.5) * dz;
      worst_grad = std::max(worst_grad, std::abs(g[3 * c + 2] - dpdz) / std::abs(dpdz));
      worst_p = std::max(worst_p, std::abs(p[c] - (101325.0 - dpdz * (L - z))) / (std::abs(dpdz) * L));
      worst_u = std::max(worst_u, std::abs(v[3 * c + 2] - u) / u);
    }
  };
  drive(controller, {6, 0.05, sources, observe});
  ASSERT_EQ(fluid.join(), 0) << fluid.error();
  std::printf("bed: dp/dz %.1f Pa/m; relative errors: gradient %.2e, pressure %.2e, velocity %.2e\n", dpdz, worst_grad,
              worst_p, worst_u);
  EXPECT_LT(worst_grad, 1e-6);
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_u, 1e-9);
}

TEST(CoupledRun, ControllerWithoutSolidFractionIsRefused) {
  Box box("serial");
  auto controller = box.controller();
  testing::FluidThread fluid(box.scene, box.dir.path());
  bridge::FieldOffer offer{bridge::catalogue_fields({"heat_source"}), bridge::catalogue_reads({"gas_temperature"})};
  try {
    controller.accept(offer);
    FAIL() << "accepted a fluid whose required field nobody writes";
  } catch (const bridge::BridgeError& e) {
    EXPECT_EQ(e.code(), bridge::ErrorCode::missing_field) << e.what();
  }
  EXPECT_EQ(fluid.join(), -1);
  EXPECT_NE(fluid.error().find("solid_volume_fraction"), std::string::npos) << fluid.error();
}

}  // namespace
}  // namespace kiln::fluid
