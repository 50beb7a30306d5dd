// Outlets: a particle whose centre crosses an outlet plane (or enters an outlet box) leaves the
// run when it does, and the outlet books its mass, water, enthalpy and temperature.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dem/dem_test_support.hpp"
#include "kiln/scene/scene_file.hpp"
#include "outlets/outlet.hpp"

namespace kiln::particles::outlets {
namespace {

using dem::NewParticle;

std::vector<Outlet> outlets_of(const std::string& toml) {
  return outlets_from_scene(SceneFile::parse(toml, "outlet_test.toml"));
}

dem::DemSystem free_flight(double dt) {
  return dem::DemSystem(dem::testing::settings(dt), dem::testing::contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 1000\n"
                                                                                 "restitution = 0.5\nfriction = 0.0"));
}

NewParticle particle(dem::Vec3 x, double mass_kg, dem::Vec3 v = {}, double temperature_K = 293.15) {
  NewParticle p;
  p.position = x;
  p.velocity = v;
  p.radius_m = 1e-3;
  p.mass_kg = mass_kg;
  p.temperature_K = temperature_K;
  return p;
}

const char* plane_at_x_1cm = R"([[outlets]]
region = {shape = "plane", point_m = [0.01, 0, 0], normal = [1, 0, 0]}
)";

// Three particles fly along +x at 1 m/s from x = 0, -0.005 and -0.02 m without gravity: their centres
// cross the plane x = 0.01 m at t = 10, 15 and 30 ms.
TEST(Outlet, ParticleCrossingAPlaneLeavesWhenItsCentreCrosses) {
  auto outlets = outlets_of(plane_at_x_1cm);
  const double dt = 1e-4;
  auto dem = free_flight(dt);
  for (const double x0 : {0.0, -0.005, -0.02})
    dem.add(particle({x0, 10 * x0, 0}, 1e-5, {1, 0, 0}));
  while (dem.time() < 0.025) {
    dem.step();
    remove_departed(dem, outlets, {}, [&](std::size_t i) { dem.swap_remove(i); });
  }
  const auto& o = outlets[0];
  ASSERT_EQ(o.count, 2);
  EXPECT_EQ(dem.size(), 1u);
  EXPECT_NEAR(dem.position(0).x, -0.02 + dem.time(), 1e-12);  // the third is still on its way
  ASSERT_EQ(o.departures.size(), 2u);
  EXPECT_NEAR(o.departures[0].time_s, 0.010, dt + 1e-12);
  EXPECT_NEAR(o.departures[1].time_s, 0.015, dt + 1e-12);
  EXPECT_EQ(o.departures[0].id, 0);
  EXPECT_EQ(o.departures[1].id, 1);
  EXPECT_DOUBLE_EQ(o.mass_kg, 2e-5);
}

// What the outlet books: the DEM's mass and (without a thermal view) its temperature, the water and
// enthalpy of the thermal view; totals are the sums, the temperature sum is mass-weighted.
TEST(Outlet, BooksMassWaterEnthalpyAndTemperatureOfEveryDeparture) {
  auto outlets = outlets_of(R"([[outlets]]
region = {shape = "box", min_m = [0, 0, 0], max_m = [1, 1, 1]}
)");
  auto dem = free_flight(1e-4);
  const std::vector<double> x{0.5, -0.5, 0.25, 2.0}, mass{1.0, 2.0, 3.0, 4.0}, water{0.1, 0.2, 0.3, 0.4};
  for (std::size_t i = 0; i < x.size(); ++i)
    dem.add(particle({x[i], 0.5, 0.5}, mass[i], {}, 300.0 + static_cast<double>(i)));
  ThermalView thermal;
  thermal.water_kg = [&](std::size_t i) { return water[i]; };
  thermal.enthalpy_J = [&](std::size_t i) { return 1000.0 * mass[i]; };
  std::vector<std::size_t> removed;
  const auto gone = remove_departed(dem, outlets, thermal, [&](std::size_t i) { removed.push_back(i); });
  // particles 0 and 2 are inside the box; removed from the highest index down
  EXPECT_EQ(gone, 2u);
  EXPECT_EQ(removed, (std::vector<std::size_t>{2, 0}));
  const auto& o = outlets[0];
  EXPECT_EQ(o.count, 2);
  EXPECT_DOUBLE_EQ(o.mass_kg, 1.0 + 3.0);
  EXPECT_DOUBLE_EQ(o.water_kg, 0.1 + 0.3);
  EXPECT_DOUBLE_EQ(o.enthalpy_J, 1000.0 * (1.0 + 3.0));
  EXPECT_DOUBLE_EQ(o.temperature_mass_sum, 300.0 * 1.0 + 302.0 * 3.0);
  EXPECT_DOUBLE_EQ(o.departures[1].temperature_K, 302.0);
  // a thermal view with temperatures overrides the DEM's
  thermal.temperature_K = [](std::size_t) { return 400.0; };
  remove_departed(dem, outlets, thermal, [](std::size_t) {});
  EXPECT_DOUBLE_EQ(outlets[0].departures.back().temperature_K, 400.0);
}

TEST(Outlet, FirstOutletThatCapturesBooksTheParticle) {
  auto outlets = outlets_of(std::string(plane_at_x_1cm) + R"([[outlets]]
region = {shape = "plane", point_m = [0, 0, 0], normal = [1, 0, 0]}
)");
  ASSERT_EQ(outlets.size(), 2u);
  EXPECT_EQ(outlets[1].label, "[[outlets]] #2");
  auto dem = free_flight(1e-4);
  dem.add(particle({0.02, 0, 0}, 1.0));  // beyond both planes
  dem.add(particle({0.005, 0, 0}, 2.0));  // beyond the second only
  remove_departed(dem, outlets, {}, [](std::size_t) {});
  EXPECT_EQ(outlets[0].count, 1);
  EXPECT_DOUBLE_EQ(outlets[0].mass_kg, 1.0);
  EXPECT_EQ(outlets[1].count, 1);
  EXPECT_DOUBLE_EQ(outlets[1].mass_kg, 2.0);
}

TEST(Outlet, BoxIsOpenAndPlaneSideIsStrict) {
  const auto box = outlets_of("[[outlets]]\nregion = {shape = \"box\", min_m = [0, 0, 0], max_m = [1, 2, 3]}\n");
  EXPECT_TRUE(box[0].captures({0.5, 1.9, 2.9}));
  EXPECT_FALSE(box[0].captures({0.5, 2.1, 1.0}));
  EXPECT_FALSE(box[0].captures({0.0, 1.0, 1.0}));  // on the face: not inside
  const auto plane = outlets_of("[[outlets]]\nregion = {shape = \"plane\", point_m = [0, 0, 1], normal = [0, 0, -2]}\n");
  EXPECT_TRUE(plane[0].captures({5, 5, 0.999}));
  EXPECT_FALSE(plane[0].captures({5, 5, 1.0}));
  EXPECT_FALSE(plane[0].captures({5, 5, 1.001}));
}

TEST(Outlet, SceneWithoutOutletsHasNoneAndABadBoxIsRefused) {
  EXPECT_TRUE(outlets_of("[run]\nmode = \"dem\"\n").empty());
  try {
    (void)outlets_of("[[outlets]]\nregion = {shape = \"box\", min_m = [0, 0, 0], max_m = [1, -1, 1]}\n");
    FAIL() << "a box with max below min was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("every component must exceed min_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kiln::particles::outlets
