// [[insertion]] type = "file": the particles of a text file, with the velocity, size, temperature
// and moisture of each row (oracle: the numbers the test wrote), the scene's values for the
// columns left out, and one clear error for a bad file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "insertion/insertion.hpp"
#include "kiln/scene/scene_error.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/dem_scene.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles {
namespace {

namespace fs = std::filesystem;

std::string scene_with(const std::string& insertion) {
  return testing::dem_table("1e-5") + testing::dry_density(2000) + testing::soft_hertz_mindlin(0.5, 0.3) +
         "[[insertion]]\ntype = \"file\"\nfile = \"bed.csv\"\n" + insertion;
}

TEST(FileInsertion, PutsEveryRowWhereTheFileSaysWithItsState) {
  const auto dir = fs::temp_directory_path() / "kiln_file_insertion";
  fs::create_directories(dir);
  std::ofstream(dir / "bed.csv") << "# a settled bed\nx_m,y_m,z_m,diameter_m,vz_m_per_s,temperature_K,moisture_dry_basis\n"
                                    "0.01,0.02,0.03,0.002,-0.5,310.5,0.25\n0.04,0.05,0.06,0.003,0,320,0.5\n";
  auto d = dem::build_dem_scene(
      SceneFile::parse(scene_with("temperature_K = 300\nvelocity_m_per_s = [1, 0, 0]\n"), (dir / "s.toml").string()));
  const auto added = d.system->size() == 0 ? d.insert(0.0, 1e-5) : std::vector<std::size_t>{};
  ASSERT_EQ(added.size(), 2u);
  const auto& sys = *d.system;
  EXPECT_EQ(sys.position(1).y, 0.05);
  EXPECT_EQ(sys.radius(0), 0.001);
  EXPECT_EQ(sys.velocity(0).z, -0.5);
  EXPECT_EQ(sys.velocity(0).x, 1.0);  // no vx column: the scene's velocity
  EXPECT_EQ(sys.temperature(1), 320.0);
  EXPECT_NEAR(sys.mass(1), 2000 * M_PI * 0.003 * 0.003 * 0.003 / 6, 1e-18);
  EXPECT_EQ(d.inserters[0]->moisture_dry_basis(0), 0.25);
  EXPECT_EQ(d.inserters[0]->moisture_dry_basis(1), 0.5);
  EXPECT_TRUE(d.insert(1.0, 1e-5).empty());  // all at once
  fs::remove_all(dir);
}

TEST(FileInsertion, BadFilesAreRefusedWithTheLine) {
  const auto dir = fs::temp_directory_path() / "kiln_file_insertion_bad";
  fs::create_directories(dir);
  const std::pair<std::string, std::string> cases[] = {
      {"x_m,y_m,z_m,colour\n0,0,0,1\n", "unknown column 'colour'"},
      {"x_m,y_m,z_m\n0,0,0\n", "no diameter_m column"},
      {"x_m,y_m,z_m,diameter_m\n0,0,0,0.001\n0,0\n", "line 3 has 2 values"},
      {"x_m,y_m,z_m,diameter_m\n0,0,0,-1\n", "line 2: diameter_m = -1 is out of range"},
      {"x_m,y_m,z_m,diameter_m,temperature_K\n0,0,nan,0.001,300\n", "z_m = nan is not finite"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(dir / "bed.csv") << text;
    try {
      (void)dem::build_dem_scene(SceneFile::parse(scene_with(""), (dir / "s.toml").string()));
      ADD_FAILURE() << text;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.toml:"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kiln::particles
