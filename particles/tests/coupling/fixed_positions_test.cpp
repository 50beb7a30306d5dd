// [particles] positions_file: fixed particles of a coupled run without [dem] taken from a text file
// or from a DEM restart file (a bed settled by a `dem` run, cases/coke_silo). Oracles: the numbers
// the test itself wrote (text file) and the last snapshot of the DEM run that wrote the restart file
// (particles.h5, written by a different code path than restart.h5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "kiln/io/hdf5.hpp"
#include "kiln/scene/scene_error.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/coupled_particles.hpp"
#include "runs/run_modes.hpp"
#include "kiln/testing/run_table.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles {
namespace {

namespace fs = std::filesystem;

std::string coupled_scene(std::size_t count, const std::string& file) {
  return kiln::testing::run_table("coupled", 1.0, 0.5) + fmt::format(R"(
[particles]
count = {}
diameter_m = 0.003
temperature_K = 300.0
positions_file = "{}"
[material]
dry_density_kg_per_m3 = 1000.0
solid_heat_capacity_J_per_kgK = 850.0
[heat_transfer]
model = "ranz_marshall"
)",
                     count, file);
}

std::vector<std::array<double, 3>> positions_of(const SceneFile& scene) {
  const auto p = CoupledParticles::from_scene(scene);
  std::vector<Vec3> x, v;
  std::vector<double> d;
  p.gather(x, v, d);
  std::vector<std::array<double, 3>> out;
  for (const auto& q : x) out.push_back({q.x, q.y, q.z});
  return out;
}

TEST(FixedPositions, TextFileGivesThePositionsInItsOrder) {
  const auto dir = fs::temp_directory_path() / "kiln_fixed_positions_csv";
  fs::create_directories(dir);
  std::ofstream(dir / "bed.csv") << "x_m,y_m,z_m\n0.01,0.02,0.03\n# comment\n0.04, 0.05, 0.06\n0.07 0.08 0.09\n";
  const auto got = positions_of(SceneFile::parse(coupled_scene(3, "bed.csv"), (dir / "s.toml").string()));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], (std::array<double, 3>{0.01, 0.02, 0.03}));
  EXPECT_EQ(got[1], (std::array<double, 3>{0.04, 0.05, 0.06}));
  EXPECT_EQ(got[2], (std::array<double, 3>{0.07, 0.08, 0.09}));
  // a count that does not match the file is refused with a message naming both
  try {
    positions_of(SceneFile::parse(coupled_scene(4, "bed.csv"), (dir / "s.toml").string()));
    ADD_FAILURE() << "a count that does not match the file was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 3 particles but [particles] count = 4"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.csv") << "0.01,0.02,0.03\n0.04,oops,0.06\n";
  EXPECT_THROW(positions_of(SceneFile::parse(coupled_scene(2, "bad.csv"), (dir / "s.toml").string())), SceneError);
  fs::remove_all(dir);
}

TEST(FixedPositions, DemRestartFileGivesTheSettledBed) {
  const auto dir = fs::temp_directory_path() / "kiln_fixed_positions_h5";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto dem_scene = dir / "settle.toml";
  std::ofstream(dem_scene) << kiln::testing::run_table("dem", 0.05, 0.01, "output_interval_s = 0.05\n") +
                                  testing::dem_table("2e-5", "restart_interval_s = 0.05\n") + testing::dry_density(1000) +
                                  testing::soft_hertz_mindlin(0.5, 0.4) + testing::box_walls({0.03, 0.03, 0.1}) +
                                  testing::pack(120, "0.003", {0.03, 0.03, 0.04});
  RunOptions o{dem_scene, dir / "dem", 1, false, {}};
  ASSERT_EQ(run_dem(SceneFile::load(dem_scene), o), 0);
  ASSERT_TRUE(fs::exists(dir / "dem" / "restart.h5"));
  // the oracle: the last snapshot of the same run (t = 0.05 s), by particle id
  auto f = h5::File::open_read(dir / "dem" / "particles.h5");
  const auto snaps = f.root().open_group("snapshots");
  std::string last;
  for (int k = 0; snaps.has(fmt::format("{:06d}", k)); ++k) last = fmt::format("{:06d}", k);
  const auto g = snaps.open_group(last);
  EXPECT_NEAR(g.double_attribute("time_s"), 0.05, 1e-12);
  const auto pos = g.read_doubles("position_m");
  ASSERT_EQ(pos.size(), 3u * 120u);
  std::vector<std::array<double, 3>> want;
  for (std::size_t i = 0; i < 120; ++i) want.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});

  auto got = positions_of(SceneFile::parse(coupled_scene(120, "dem/restart.h5"), (dir / "s.toml").string()));
  ASSERT_EQ(got.size(), 120u);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  for (const auto& q : got) {  // settled inside the box, below the pack region's top
    EXPECT_GT(q[0], 0.0);
    EXPECT_LT(q[0], 0.03);
    EXPECT_GT(q[2], 0.0);
    EXPECT_LT(q[2], 0.04);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kiln::particles
