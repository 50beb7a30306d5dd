// Contact conduction: two touching spheres relax at the rate the Chaudhuri conductance gives
// (integrated by ThermalCore), pair heat is exactly antisymmetric, walls at a fixed temperature
// heat a resting sphere and book it, and the Sun-Chen heat follows Li-Mason eq. 21-23.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "contact_heat/conduction.hpp"
#include "runs/dem_scene.hpp"
#include "kiln/scene/scene_file.hpp"
#include "support/contact_heat_scene.hpp"
#include "support/dem_box_scene.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles::dem {
namespace {

std::string scene_text(const std::string& heat_model, double heat_capacity, const std::string& extra = "") {
  return testing::contact_heat_scene("model = \"" + heat_model + "\"", 1.0, heat_capacity, "0.0005", extra);
}

// Two spheres held at overlap delta: Chaudhuri k_c = 2 k a with the Hertz contact radius
// a = (3 F R* / (4 E*))^(1/3) = sqrt(R* delta) (rotary-drum seed eq. 46 with eq. 7), so
// dT/dt = -k_c (1/C_1 + 1/C_2) dT: the difference decays as exp(-2 k_c t / (m c)).
TEST(ContactConduction, TwoTouchingSpheresRelaxAtTheChaudhuriRate) {
  const double r = 5e-3, delta = 5e-5, c = 1e-2, k = 1.0;  // tiny heat capacity: a fast test
  const auto scene = SceneFile::parse(scene_text("chaudhuri", c), "heat.toml");
  auto d = build_dem_scene(scene);
  ThermalCore core(scene);
  auto& dem = *d.system;
  dem.set_threads(1);
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const Vec3 xa{0, 0, 0}, xb{2 * r - delta, 0, 0};
  dem.add({xa, {}, {}, r, m, 300.0});
  dem.add({xb, {}, {}, r, m, 400.0});
  core.append({2 * r, 300.0, 0.0});
  core.append({2 * r, 400.0, 0.0});
  const double kc = 2 * k * std::sqrt(0.5 * r * delta);
  const double rate = 2 * kc / (m * c);
  const double dt = dem.settings().time_step_s, t_end = 2.0 / rate;
  double t = 0;
  while (t < t_end - 0.5 * dt) {
    dem.step();  // one step per window: the window-average heat goes to ThermalCore
    core.advance(t, dt, {}, dem.take_heat_W(dt));
    for (std::size_t i = 0; i < 2; ++i) dem.set_temperature(i, core.temperature_K()[i]);
    dem.set_position(0, xa);  // hold the pair at its overlap
    dem.set_position(1, xb);
    dem.set_velocity(0, {});
    dem.set_velocity(1, {});
    t += dt;
  }
  const double diff = core.temperature_K()[1] - core.temperature_K()[0];
  const double expected = 100.0 * std::exp(-rate * t);
  std::printf("[oracle] conduction: dT %.5f K after %.4g s, expected %.5f K (rate %.4g 1/s)\n", diff, t, expected, rate);
  EXPECT_NEAR(diff, expected, 5e-3 * expected);
  EXPECT_NEAR(core.temperature_K()[0] + core.temperature_K()[1], 700.0, 1e-9);  // energy conserved
}

TEST(ContactConduction, PairHeatIsExactlyAntisymmetricInADenseCloud) {
  for (const std::string model : {"chaudhuri", "sun_chen"}) {
    auto d = build_dem_scene(SceneFile::parse(scene_text(model, 800.0), "heat.toml"));
    auto& dem = *d.system;
    dem.set_threads(1);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r = 1e-3;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k)
          dem.add({{i * 1.95 * r, j * 1.95 * r, k * 1.95 * r}, {}, {}, r * (0.98 + 0.04 * u(rng)), 1e-5, 300 + 100 * u(rng)});
    dem.step();
    const auto q = dem.take_heat_W(dem.settings().time_step_s);
    double sum = 0, magnitude = 0;
    for (double x : q) {
      sum += x;
      magnitude += std::abs(x);
    }
    EXPECT_GT(magnitude, 0.0) << model;
    EXPECT_LT(std::abs(sum), 1e-13 * magnitude) << model;
  }
}

// A sphere resting on a plane at 400 K: k_c = 4 k_p k_w/(k_p + k_w) a with a = sqrt(r delta)
// (eq. 46 for a particle-wall contact); the wall books what it gave.
TEST(WallConduction, HotWallHeatsARestingSphereAndBooksIt) {
  const double r = 5e-3, delta = 4e-5;
  auto d = build_dem_scene(SceneFile::parse(scene_text("wall_conduction", 800.0, testing::hot_floor(400, 9.0)), "wall.toml"));
  auto& dem = *d.system;
  dem.set_threads(1);
  dem.add({{0, 0, r - delta}, {}, {}, r, 1e-3, 300.0});
  dem.step();
  const double dt = dem.settings().time_step_s;
  const double delta_now = r - dem.position(0).z;  // the step moved it a little
  const double expected = 4 * 1.0 * 9.0 / 10.0 * std::sqrt(r * delta_now) * 100.0;
  const auto q = dem.take_heat_W(dt);
  EXPECT_NEAR(q[0], expected, 2e-3 * expected);
  EXPECT_NEAR(dem.wall_heat_out_J()[0], q[0] * dt, 1e-15);
}

// Li-Mason eq. 22-23: r_c is the radius of the circle on both sphere surfaces; eq. 21 the heat.
TEST(SunChen, ContactRadiusLiesOnBothSpheresAndHeatFollowsEq21) {
  const double r1 = 1e-3, r2 = 1.5e-3, d = 2.45e-3;
  const double rc = contact_heat::lens_radius(r1, r2, d);
  const double a = std::sqrt(r1 * r1 - rc * rc);  // the circle's distance from centre 1
  EXPECT_NEAR(std::hypot(d - a, rc), r2, 1e-15);
  EXPECT_NEAR(contact_heat::plane_cut_radius(r1, 1e-4), std::sqrt(r1 * r1 - 0.9e-3 * 0.9e-3), 1e-15);
  const double e = std::sqrt(2500.0 * 800.0 * 1.0), dt = 1e-5;
  EXPECT_NEAR(contact_heat::sun_chen_heat_J(300, 400, rc, dt, e, e), 100 * M_PI * rc * rc * std::sqrt(dt) * e / 2, 1e-18);
}

}  // namespace
}  // namespace kiln::particles::dem
