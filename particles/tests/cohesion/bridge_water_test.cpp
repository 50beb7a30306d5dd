// Bridges of the particles' own surface water: the bridge volume follows the surface water of two
// drying particles and the force falls to zero at dry-out, with the water books closed; in a chain
// of particles that forms, stretches and ruptures bridges, the liquid in bridges is at every step
// the bridged share of the bridged particles' surface water.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <fmt/format.h>

#include "cohesion_test_support.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/testing/process.hpp"
#include "runs/restart.hpp"
#include "runs/thermal_ledger.hpp"

namespace kiln::particles::dem {
namespace {

constexpr double kTheta = 0.5236;

std::string surface_water(double fraction, const std::string& model, double viscosity = 1e-3) {
  return fmt::format("model = \"{}\"\nliquid = \"surface_water\"\nbridged_water_fraction = {}\n"
                     "contact_angle_rad = {}\nliquid_viscosity_Pa_s = {}",
                     model, fraction, kTheta, viscosity);
}

// The capillary force of equal spheres of radius R at separation H holding volume V, from the papers
// (Willett et al. 2000 closed form; Mikami et al. 1998, seed eq. 10-13).
double paper_force(const std::string& model, double R, double H, double V) {
  constexpr double gamma = 0.0728;
  if (model == "liquid_bridge_mikami") return testing::mikami_paper(R, H, V, gamma, kTheta, false);
  const double s = 0.5 * H * std::sqrt(R / V);
  return 2 * M_PI * R * gamma * std::cos(kTheta) / (1 + 2.1 * s + 10 * s * s);
}

class TwoDryingParticles : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoDryingParticles, BridgeFollowsTheSurfaceWater) {
  particles::testing::DryingSceneOptions o;
  o.drying = "constant_rate";  // all the water is surface water
  o.gas_temperature_K = 373.15;
  ThermalCore core(particles::testing::drying_scene(o));
  const double r = 0.5 * o.diameter_m;
  for (int k = 0; k < 2; ++k) core.append(ParticleSpec{o.diameter_m, 300.0, k == 0 ? 0.05 : 0.1});
  ThermalLedger ledger(core);

  DemSystem dem(testing::settings(1e-7), testing::soft_contact());
  dem.set_threads(1);
  dem.set_cohesion(testing::cohesion_model(surface_water(0.8, GetParam(), 0.0)));
  dem.add({{0, 0, 0}, {}, {}, r, core.mass_kg(0)});
  dem.add({{2 * r - 1e-9, 0, 0}, {}, {}, r, core.mass_kg(1)});
  const double rho = water::saturated_liquid_density(293.15);
  auto sync = [&] {
    for (std::size_t i = 0; i < 2; ++i) {
      dem.set_mass_radius(i, core.mass_kg(i), r);
      dem.set_surface_water(i, core.surface_water_kg(i));
    }
  };
  sync();
  dem.step();  // touching: the bridge forms
  ASSERT_EQ(dem.bridge_stats().pair_bridges, 1);
  const double gap = 2e-6;
  auto hold_apart = [&] {  // at rest, 2 um apart: only the bridge acts
    dem.set_position(0, {0, 0, 0});
    dem.set_position(1, {2 * r + gap, 0, 0});
    dem.set_velocity(0, {});
    dem.set_velocity(1, {});
    dem.step();
  };
  hold_apart();
  double first_force = dem.force(0).x, worst = 0, worst_force = 0;
  ASSERT_GT(first_force, 0);
  bool dried = false;
  int bridged_windows = 0;
  double last_force = 0;
  particles::testing::run_windows(core, particles::testing::dry_air(o.gas_temperature_K, 1.0), 400.0, 0.2, [&](double) {
    if (dried) return;
    ledger.add_window(core);
    sync();
    hold_apart();
    const auto m = core.moisture_kg();
    const double water = std::max(m[0], 0.0) + std::max(m[1], 0.0);
    if (dem.bridge_stats().pair_bridges == 0) {
      dried = true;
      EXPECT_EQ(dem.force(0).x, 0.0) << "no bridge, no force";
      EXPECT_EQ(dem.bridge_liquid_kg(), 0.0);
      // ruptured only when the water is (nearly) gone: below min_volume_ratio x R^3
      EXPECT_LT(water * 0.8 / rho, 1e-5 * r * r * r * 1.0001);
      return;
    }
    // one bridge each: V = f (W_0 + W_1) / rho, the bridged share of both particles' water
    ++bridged_windows;
    last_force = dem.force(0).x;
    const double expected = 0.8 * water;
    worst = std::max(worst, std::abs(dem.bridge_liquid_kg() - expected) / expected);
    EXPECT_NEAR(dem.bridge_liquid_kg(), expected, 1e-12 * expected);
    const double sep = dem.position(1).x - dem.position(0).x - 2 * r;
    const double oracle = paper_force(GetParam(), r, sep, expected / rho);
    EXPECT_NEAR(dem.force(0).x, oracle, 1e-9 * oracle);
    worst_force = std::max(worst_force, std::abs(dem.force(0).x / oracle - 1));
  });
  EXPECT_TRUE(dried) << "the particles did not dry out in 400 s";
  const auto books = ledger.close(core);
  std::printf("[oracle] %d windows with a bridge (force %.4e N after forming, %.4e N in the last), bridge liquid vs "
              "0.8 x surface water: worst rel. %.1e; water book closes to %.1e\n",
              bridged_windows, first_force, last_force, worst, books.water_relative_residual());
  EXPECT_GT(bridged_windows, 20);
  std::printf("[oracle] %s: force vs the paper's law at the bridge's volume: worst rel. %.1e\n", GetParam(),
              worst_force);
  EXPECT_LT(books.water_relative_residual(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BridgeWater, TwoDryingParticles,
                         ::testing::Values("liquid_bridge_mikami", "liquid_bridge_willett"));

// A chain of five particles on a floor with unequal surface water, pulled apart one by one: bridges
// form at contact, stretch, share their particles' water and rupture. At every step the liquid in
// bridges is f x the surface water of the particles that hold a bridge (equal shares add up), and
// none of a particle without a bridge.
TEST(BridgeWater, LiquidInBridgesIsTheBridgedShareAtEveryStep) {
  const double r = 1e-3, f = 0.6;
  DemSystem dem(testing::settings(1e-6), testing::soft_contact(), testing::floor_at(0.0));
  dem.set_threads(1);
  dem.set_cohesion(testing::cohesion_model(surface_water(f, "liquid_bridge_willett")));
  const double water[5] = {2e-9, 5e-9, 1e-9, 0.0, 3e-9};
  for (int k = 0; k < 5; ++k) {
    dem.add({{k * (2 * r - 1e-7), 0, r - 1e-7}, {}, {}, r, 1e-3});
    dem.set_surface_water(static_cast<std::size_t>(k), water[k]);
  }
  int most = 0, ruptures_seen = 0, last_bridges = 0;
  double worst = 0;
  for (int step = 0; step < 8000; ++step) {
    if (step == 10)  // pull: each particle moves away from the floor and from its left neighbour
      for (std::size_t k = 0; k < 5; ++k) {
        const double c = static_cast<double>(k + 1);
        dem.set_velocity(k, {0.1 * c, 0, 0.05 * c});
      }
    dem.step();
    double bridged = 0;
    for (std::size_t k = 0; k < 5; ++k)
      if (dem.bridges(k) > 0) bridged += f * water[k];
    const int n = static_cast<int>(dem.bridge_stats().pair_bridges + dem.bridge_stats().wall_bridges);
    most = std::max(most, n);
    if (n < last_bridges) ++ruptures_seen;
    last_bridges = n;
    const double in_bridges = dem.bridge_liquid_kg();
    if (bridged > 0) worst = std::max(worst, std::abs(in_bridges - bridged) / bridged);
    ASSERT_NEAR(in_bridges, bridged, 1e-9 * std::max(bridged, 1e-30)) << "step " << step;
  }
  std::printf("[oracle] chain: up to %d bridges, %d steps with ruptures, bridged liquid vs f x water: worst rel. %.1e\n",
              most, ruptures_seen, worst);
  EXPECT_GE(most, 8);  // 4 pairs + 4 wall bridges (particle 3 is dry but its neighbours are wet)
  EXPECT_GT(ruptures_seen, 0);
  EXPECT_EQ(last_bridges, 0);
}

}  // namespace
}  // namespace kiln::particles::dem

namespace kiln::particles::dem {
namespace {

// A restart file carries the bridges (their volumes, the particles' surface water and bridge counts):
// the continued run matches the uninterrupted one bit for bit.
TEST(BridgeWater, RestartCarriesTheBridges) {
  const double r = 1e-3;
  auto build = [&] {
    auto dem = std::make_unique<DemSystem>(testing::settings(1e-6), testing::soft_contact(), testing::floor_at(0.0));
    dem->set_threads(1);
    dem->set_cohesion(testing::cohesion_model(surface_water(0.7, "liquid_bridge_mikami")));
    return dem;
  };
  auto a = build();
  for (int k = 0; k < 3; ++k) {
    a->add({{k * (2 * r - 1e-7), 0, r - 1e-7}, {0.05 * k, 0, 0.02 * k}, {}, r, 1e-3});
    a->set_surface_water(static_cast<std::size_t>(k), 1e-9 * (k + 1));
  }
  for (int s = 0; s < 200; ++s) a->step();
  const kiln::testing::TempDir dir;
  write_restart(dir.path() / "restart.h5", a->state(), {});
  a->request_rebuild();
  RestartExtras extras;
  auto b = build();
  b->restore(read_restart(dir.path() / "restart.h5", extras));
  ASSERT_GT(a->bridge_liquid_kg(), 0.0);
  EXPECT_EQ(b->bridge_liquid_kg(), a->bridge_liquid_kg());
  for (int s = 0; s < 1000; ++s) {
    a->step();
    b->step();
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a->position(i).x, b->position(i).x);
    EXPECT_EQ(a->position(i).z, b->position(i).z);
  }
  EXPECT_EQ(a->bridge_liquid_kg(), b->bridge_liquid_kg());
  EXPECT_EQ(a->bridge_stats().pair_bridges, b->bridge_stats().pair_bridges);
}

}  // namespace
}  // namespace kiln::particles::dem
