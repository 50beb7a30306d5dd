// Whole-scene DEM runs: settled bed solid fraction, restart continuity, periodic boundaries and
// thread determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "runs/dem_scene.hpp"
#include "runs/restart.hpp"
#include "kiln/scene/scene_file.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles::dem {
namespace {

DemScene scene_from(const std::string& text) {
  const auto scene = SceneFile::parse(text, "bed_test.toml");
  auto d = build_dem_scene(scene);
  d.insert(0.0, 0.0);
  return d;
}

// Volume of the part of a sphere (centre height zc, radius r) between heights a and b.
double sphere_slab_volume(double zc, double r, double a, double b) {
  auto below = [&](double h) {  // volume of the sphere under height h
    const double t = std::clamp(h - (zc - r), 0.0, 2 * r);
    return M_PI * t * t * (3 * r - t) / 3.0;
  };
  return below(b) - below(a);
}

const std::string kBed = R"(
[dem]
time_step_s = 2e-5
neighbour_skin_m = 0.0008
periodic = "xy"
domain_min_m = [0, 0, 0]
domain_max_m = [0.032, 0.032, 1]
[material]
dry_density_kg_per_m3 = 2500
)" + testing::soft_hertz_mindlin(0.3, 0.5) + R"(
[[walls]]
type = "plane"
point_m = [0, 0, 0]
normal = [0, 0, 1]
[[insertion]]
type = "pack"
count = 1000
diameter_m = 0.004
seed = 11
region = {shape = "box", min_m = [0, 0, 0.002], max_m = [0.032, 0.032, 0.14]}
)";

// Random packings of frictional monodisperse spheres poured under gravity settle at solid
// fractions of about 0.58-0.62 (Silbert et al. 2002, Phys. Rev. E 65:031304, phi ~ 0.59-0.60 at
// mu = 0.5; Scott & Kilgour 1969, random loose packing 0.60).
TEST(SettledBed, SolidFractionOfAFrictionalRandomBedIsInTheReportedRange) {
  auto d = scene_from(kBed);
  auto& dem = *d.system;
  dem.set_threads(1);
  for (int k = 0; k < 20000; ++k) dem.step();
  EXPECT_LT(dem.kinetic_energy_J(), 1e-6);  // settled
  double top = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) top = std::max(top, dem.position(i).z);
  const double a = 0.008, b = top - 0.008;  // a slab clear of the floor and the free surface
  double v = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) v += sphere_slab_volume(dem.position(i).z, dem.radius(i), a, b);
  const double phi = v / (0.032 * 0.032 * (b - a));
  std::printf("[oracle] settled bed: solid fraction %.4f in z = [%.4f, %.4f] m\n", phi, a, b);
  EXPECT_GT(phi, 0.58);
  EXPECT_LT(phi, 0.62);
}

const std::string kBox = testing::dem_table("2e-5") + testing::dry_density(2500) + testing::soft_hertz_mindlin(0.5, 0.4, "rolling_friction = 0.02\n") + testing::box_walls({0.03, 0.03, 0.1}) +
                         testing::pack(300, R"({distribution = "uniform", min = 0.003, max = 0.004})", {0.03, 0.03, 0.06},
                                       "seed = 5\n");

void expect_same_state(const DemSystem& a, const DemSystem& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position(i), b.position(i)) << "particle " << i;
    ASSERT_EQ(a.velocity(i), b.velocity(i)) << "particle " << i;
    ASSERT_EQ(a.omega(i), b.omega(i)) << "particle " << i;
  }
}

TEST(Restart, ContinuesBitForBitFromAFile) {
  const auto file = std::filesystem::temp_directory_path() / "kiln_dem_restart_test.h5";
  auto a = scene_from(kBox);
  a.system->set_threads(1);
  for (int k = 0; k < 2500; ++k) a.system->step();  // particles falling and colliding
  write_restart(file, a.system->state(), {{{"note", "x"}}, {{"totals", {1.0, 2.0}}}});
  a.system->request_rebuild();  // what a run does after writing a restart
  for (int k = 0; k < 500; ++k) a.system->step();

  auto b = scene_from(kBox);  // the same scene, then the restart file replaces its state
  b.system->set_threads(1);
  RestartExtras extras;
  b.system->restore(read_restart(file, extras));
  EXPECT_EQ(extras.text.at("note"), "x");
  EXPECT_EQ(extras.numbers.at("totals"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(b.system->steps(), 2500);
  for (int k = 0; k < 500; ++k) b.system->step();
  expect_same_state(*a.system, *b.system);
  EXPECT_GT(a.system->contacts(), 20u);  // the state carried real contact history
  std::filesystem::remove(file);
}

TEST(Determinism, TwoRunsWithTwoThreadsAreIdentical) {
  auto a = scene_from(kBox), b = scene_from(kBox);
  a.system->set_threads(2);
  b.system->set_threads(2);
  for (int k = 0; k < 400; ++k) {
    a.system->step();
    b.system->step();
  }
  expect_same_state(*a.system, *b.system);
}

constexpr const char* kPeriodicPair = R"(
[dem]
time_step_s = 1e-6
neighbour_skin_m = 0.0002
gravity_m_per_s2 = [0, 0, 0]
periodic = "x"
domain_min_m = [0, -1, -1]
domain_max_m = [0.02, 1, 1]
[contact]
model = "hertz_mindlin"
youngs_modulus_Pa = 1e8
poisson_ratio = 0.3
restitution = 1.0
friction = 0.0
)";

// Two equal elastic spheres that meet across the periodic side x = L exchange their velocities
// (head-on elastic collision of equal masses) and stay inside [0, L).
TEST(Periodic, SpheresCollideAcrossThePeriodicSideAndWrap) {
  const auto scene = SceneFile::parse(kPeriodicPair, "periodic.toml");
  auto d = build_dem_scene(scene);
  auto& dem = *d.system;
  dem.set_threads(1);
  const double r = 1e-3, m = 1e-5, L = 0.02;
  dem.add({{L - 1.5 * r, 0, 0}, {0.2, 0, 0}, {}, r, m});  // moving towards x = L
  dem.add({{0.6 * r, 0, 0}, {-0.1, 0, 0}, {}, r, m});     // moving towards x = 0
  for (int k = 0; k < 20000; ++k) dem.step();
  EXPECT_NEAR(dem.velocity(0).x, -0.1, 1e-4);
  EXPECT_NEAR(dem.velocity(1).x, 0.2, 1e-4);
  for (int k = 0; k < 200000; ++k) dem.step();  // both cross the periodic side again
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(dem.arrays().x[dem.slot(i)], -1e-4);
    EXPECT_LT(dem.arrays().x[dem.slot(i)], L + 1e-4);
  }
}

}  // namespace
}  // namespace kiln::particles::dem
