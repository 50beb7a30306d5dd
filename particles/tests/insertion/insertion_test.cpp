// Insertion: packing without overlap, the mass flow of an inlet; outlet books that close.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "runs/dem_scene.hpp"
#include "kiln/testing/error_of.hpp"
#include "kiln/scene/scene_file.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles::dem {
namespace {

const std::string kBase = testing::dem_table("1e-5") + testing::dry_density(1000) + testing::soft_hertz_mindlin(0.3, 0.5);

DemScene build(const std::string& extra) {
  return build_dem_scene(SceneFile::parse(kBase + extra, "insertion_test.toml"));
}

std::size_t overlapping_pairs(const DemSystem& dem) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < dem.size(); ++a)
    for (std::size_t b = a + 1; b < dem.size(); ++b)
      if (norm(dem.position(a) - dem.position(b)) < dem.radius(a) + dem.radius(b)) ++n;
  return n;
}

TEST(Pack, PlacesLogNormalSpheresInACylinderWithoutOverlap) {
  auto d = build(R"(
[[insertion]]
type = "pack"
count = 800
diameter_m = {distribution = "log_normal", median = 0.003, geometric_std = 1.3}
region = {shape = "cylinder", base_m = [0, 0, 0], axis = [0, 0, 1], radius_m = 0.03, length_m = 0.08}
)");
  const auto added = d.insert(0.0, 0.0);
  ASSERT_EQ(added.size(), 800u);
  const auto& dem = *d.system;
  EXPECT_EQ(overlapping_pairs(dem), 0u);
  double v = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) {
    const Vec3 x = dem.position(i);
    const double r = dem.radius(i);
    EXPECT_LE(std::hypot(x.x, x.y) + r, 0.03 + 1e-12);
    EXPECT_GE(x.z - r, -1e-12);
    EXPECT_LE(x.z + r, 0.08 + 1e-12);
    EXPECT_NEAR(dem.mass(i), 1000 * 4.0 / 3.0 * M_PI * r * r * r, 1e-15);
    v += 2 * r;
  }
  // Sizes follow the log-normal: the mean diameter is median * exp(ln^2(g)/2) = 3.107 mm.
  EXPECT_NEAR(v / dem.size(), 0.003 * std::exp(0.5 * std::pow(std::log(1.3), 2)), 5e-5);
}

TEST(Pack, RefusesARegionTooSmallForTheCount) {
  auto d = build(R"(
[[insertion]]
type = "pack"
count = 2000
diameter_m = 0.004
region = {shape = "box", min_m = [0, 0, 0], max_m = [0.02, 0.02, 0.02]}
)");
  EXPECT_THROW(d.insert(0.0, 0.0), SceneError);
}

constexpr const char* kInlet = R"(
[[insertion]]
type = "inlet"
origin_m = [0.005, 0.035, 0.1]  # edge2 points to -y: the face spans x and y 0.005..0.035, inside the box
edge1_m = [0.03, 0, 0]
edge2_m = [0, -0.03, 0]
mass_rate_kg_per_s = 0.002
velocity_m_per_s = [0, 0, -0.5]
diameter_m = {distribution = "discrete", values = [0.002, 0.003], weights = [1, 1]}
[[walls]]
type = "box"
min_m = [0, 0, 0]
max_m = [0.04, 0.04, 0.2]
open = "z-"
)";

// Inserted mass follows the rate to within one particle (the inlet only owes what is smaller than
// the next particle), and no particle is placed onto another. (The box is open at the bottom: the
// particles fall through it.)
TEST(Inlet, InsertsTheMassFlowWithoutOverlap) {
  auto d = build(kInlet);
  auto& dem = *d.system;
  dem.set_threads(1);
  const double dt = dem.settings().time_step_s;
  const double m_max = 1000 * M_PI * 0.003 * 0.003 * 0.003 / 6;
  for (int k = 0; k < 20000; ++k) {  // 0.2 s
    for (std::size_t i : d.insert(dem.time(), dt))
      for (std::size_t j = 0; j < dem.size(); ++j)
        if (j != i) {
          ASSERT_GE(norm(dem.position(i) - dem.position(j)), dem.radius(i) + dem.radius(j)) << "step " << k;
        }
    dem.step();
  }
  const double due = 0.002 * 0.2;
  EXPECT_NEAR(d.inserters[0]->inserted_mass_kg(), due, m_max);
  double total = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) total += dem.mass(i);
  EXPECT_NEAR(total, d.inserters[0]->inserted_mass_kg(), 1e-15);
  EXPECT_GT(dem.size(), 20u);
  // Particles entered on the inflow side and fell towards the floor.
  for (std::size_t i = 0; i < dem.size(); ++i) EXPECT_LT(dem.position(i).z, 0.1);
}

// Particles poured through an inlet fall out of an open-bottom box into an outlet below: what went
// in equals what is still inside plus what the outlet booked, particle for particle and kilogram
// for kilogram.
TEST(Outlet, BooksEveryParticleThatLeaves) {
  auto d = build(std::string(kInlet) + R"(
[[outlets]]
region = {shape = "plane", point_m = [0, 0, -0.01], normal = [0, 0, -1]}
)");
  auto& dem = *d.system;
  dem.set_threads(1);
  const double dt = dem.settings().time_step_s;
  std::size_t inserted = 0;
  for (int k = 0; k < 30000; ++k) {
    inserted += d.insert(dem.time(), dt).size();
    dem.step();
    outlets::remove_departed(dem, d.outlets, {}, [&](std::size_t i) { dem.swap_remove(i); });
  }
  const auto& o = d.outlets[0];
  EXPECT_GT(o.count, 10);
  EXPECT_EQ(static_cast<std::size_t>(o.count) + dem.size(), inserted);
  double inside = 0;
  for (std::size_t i = 0; i < dem.size(); ++i) inside += dem.mass(i);
  EXPECT_NEAR(inside + o.mass_kg, d.inserters[0]->inserted_mass_kg(), 1e-14);
  for (std::size_t i = 0; i < dem.size(); ++i) EXPECT_GT(dem.position(i).z, -0.01);
}

}  // namespace
}  // namespace kiln::particles::dem

namespace kiln::particles::dem {
namespace {

using kiln::testing::error_of;

// Issue 13, item 3: particles packed outside the walls got no warning.
TEST(Pack, RefusesParticlesOutsideTheWalls) {
  const std::string box = "[[walls]]\ntype = \"box\"\nmin_m = [0, 0, 0]\nmax_m = [0.04, 0.04, 0.2]\nopen = \"z+\"\n";
  const std::string pack = "[[insertion]]\ntype = \"pack\"\ncount = 10\ndiameter_m = 0.004\n";
  auto straddling = build(box + pack + "region = {shape = \"box\", min_m = [0.02, 0, 0], max_m = [0.06, 0.04, 0.04]}\n");
  const auto m = error_of([&] { (void)straddling.insert(0.0, 0.0); });
  EXPECT_NE(m.find("of the 10 packed particles lie there"), std::string::npos) << m;
  EXPECT_NE(m.find("outside [[walls]] #1 (box)"), std::string::npos) << m;
  // Above the open top is not outside: the particles fall in.
  auto above = build(box + pack + "region = {shape = \"box\", min_m = [0, 0, 0.25], max_m = [0.04, 0.04, 0.3]}\n");
  EXPECT_EQ(above.insert(0.0, 0.0).size(), 10u);
  // Far outside, already the region's centre is refused when the scene is read.
  EXPECT_NE(error_of([&] { (void)build(box + pack + "region = {shape = \"box\", min_m = [1, 1, 0], max_m = [1.1, 1.1, 0.1]}\n"); })
                .find("its centre is at (1.05, 1.05, 0.05) m, outside [[walls]] #1 (box)"),
            std::string::npos);
}

// Issue 13, item 3: a 1e6 kg/s inlet inserted 94 particles and owed the rest without a word. The
// face of 0.03 m x 0.03 m at 0.5 m/s passes at most 1000 kg/m3 x 9e-4 m2 x 0.5 m/s x 2/3 x 0.547.
TEST(Inlet, RefusesAMassFlowItsFaceCannotPass) {
  const std::string text = std::string(kInlet).replace(std::string(kInlet).find("mass_rate_kg_per_s = 0.002"), 26,
                                                       "mass_rate_kg_per_s = 1e6");
  const std::string m = error_of([&] { (void)build(text); });
  const double most = 1000 * 9e-4 * 0.5 * 2.0 / 3.0 * 0.547;
  EXPECT_NE(m.find(fmt::format("carry at most {:.4g} kg/s", most)), std::string::npos) << m;
  EXPECT_NE(m.find("1e+06 kg/s"), std::string::npos) << m;
}

}  // namespace
}  // namespace kiln::particles::dem
