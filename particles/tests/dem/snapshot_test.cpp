// Particle snapshots carry the temperatures whenever they mean something: with contact heat, or when
// a thermal core sets them (coupled runs without contact heat, e.g. cases/pneumatic_pipe, where the
// axial temperature profile comes from the snapshots); a purely mechanical DEM writes none.
#include <gtest/gtest.h>

#include <filesystem>

#include "dem/snapshot_writer.hpp"
#include "dem_test_support.hpp"
#include "kiln/io/hdf5.hpp"

namespace kiln::particles::dem {
namespace {

DemSystem two_particles() {
  DemSystem dem(testing::settings(1e-5), testing::contact_model("model = \"linear_spring_dashpot\"\n"
                                                                "normal_stiffness_N_per_m = 1e3\nrestitution = 0.8\n"
                                                                "friction = 0.3\n"));
  for (double x : {0.0, 0.01}) dem.add({{x, 0, 0}, {}, {}, 1e-3, testing::sphere_mass(1e-3, 880), 294.15});
  return dem;
}

std::filesystem::path fresh_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Snapshots, CarryTheTemperaturesAThermalCoreSet) {
  DemSystem dem = two_particles();
  EXPECT_FALSE(dem.has_temperatures());
  dem.set_temperature(0, 300.5);
  dem.set_temperature(1, 310.25);
  EXPECT_TRUE(dem.has_temperatures());
  const auto dir = fresh_dir("kiln_snapshot_temperatures");
  {
    SnapshotWriter w(dir);
    w.write(dem);
  }
  auto f = h5::File::open_read(dir / "particles.h5");
  const auto g = f.root().open_group("snapshots").open_group("000000");
  ASSERT_TRUE(g.has("temperature_K"));
  const auto T = g.read_doubles("temperature_K");
  ASSERT_EQ(T.size(), 2u);
  EXPECT_EQ(T[0], 300.5);
  EXPECT_EQ(T[1], 310.25);
}

TEST(Snapshots, OfAMechanicalDemHaveNoTemperature) {
  DemSystem dem = two_particles();
  const auto dir = fresh_dir("kiln_snapshot_no_temperatures");
  {
    SnapshotWriter w(dir);
    w.write(dem);
  }
  auto f = h5::File::open_read(dir / "particles.h5");
  EXPECT_FALSE(f.root().open_group("snapshots").open_group("000000").has("temperature_K"));
}

}  // namespace
}  // namespace kiln::particles::dem
