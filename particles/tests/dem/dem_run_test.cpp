// The dem run mode end to end: a small scene runs, writes snapshots and a restart file, and a run
// restarted from that file ends in exactly the same state as the uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "kiln/io/hdf5.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/run_modes.hpp"
#include "kiln/testing/run_table.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles {
namespace {

const std::string kScene = kiln::testing::run_table("dem", 0.06, 0.01, "output_interval_s = 0.03\n") +
                           testing::dem_table("2e-5", "restart_interval_s = 0.03\n") + testing::dry_density(2500) +
                           testing::soft_hertz_mindlin(0.5, 0.4) + testing::box_walls({0.03, 0.03, 0.1}) +
                           testing::pack(150, "0.003", {0.03, 0.03, 0.04}) + R"(
[[insertion]]
type = "inlet"
origin_m = [0, 0.03, 0.09]  # edge2 points to -y: the face spans y 0..0.03, inside the box
edge1_m = [0.03, 0, 0]
edge2_m = [0, -0.03, 0]
mass_rate_kg_per_s = 0.005
velocity_m_per_s = [0, 0, -0.3]
diameter_m = 0.003
)";

std::vector<double> last_positions(const std::filesystem::path& h5, double& time) {
  auto f = h5::File::open_read(h5);
  const auto snaps = f.root().open_group("snapshots");
  std::string last;
  for (int k = 0; snaps.has(fmt::format("{:06d}", k)); ++k) last = fmt::format("{:06d}", k);
  const auto g = snaps.open_group(last);
  time = g.double_attribute("time_s");
  return g.read_doubles("position_m");
}

TEST(DemRunMode, RunsAndARestartedRunEndsInTheSameState) {
  const auto dir = std::filesystem::temp_directory_path() / "kiln_dem_run_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto scene_a = dir / "a.toml";
  std::ofstream(scene_a) << kScene;
  RunOptions a{scene_a, dir / "a", 1, false, {}};
  ASSERT_EQ(run_dem(SceneFile::load(scene_a), a), 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "a" / "particles.xmf"));
  ASSERT_TRUE(std::filesystem::exists(dir / "a" / "restart.h5"));  // last written at t = 0.06
  // Restart from the file written at t = 0.03: keep a copy before the run overwrites it.
  const auto scene_b = dir / "b.toml";
  std::string text = kScene;
  text.replace(text.find("restart_interval_s = 0.03"), 25, "restart_from = \"mid.h5\"");
  std::ofstream(scene_b) << text;
  // Run A again only to t = 0.03 to obtain the mid-run restart file.
  const auto scene_mid = dir / "mid.toml";
  std::string mid = kScene;
  mid.replace(mid.find("end_time_s = 0.06"), 17, "end_time_s = 0.03");
  std::ofstream(scene_mid) << mid;
  RunOptions m{scene_mid, dir / "mid", 1, false, {}};
  ASSERT_EQ(run_dem(SceneFile::load(scene_mid), m), 0);
  std::filesystem::copy_file(dir / "mid" / "restart.h5", dir / "mid.h5");
  RunOptions b{scene_b, dir / "b", 1, false, {}};
  ASSERT_EQ(run_dem(SceneFile::load(scene_b), b), 0);
  double ta = 0, tb = 0;
  const auto pa = last_positions(dir / "a" / "particles.h5", ta);
  const auto pb = last_positions(dir / "b" / "particles.h5", tb);
  EXPECT_NEAR(ta, 0.06, 1e-9);
  EXPECT_NEAR(tb, 0.06, 1e-9);
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_GT(pa.size(), 3u * 150u);  // the inlet added particles
  EXPECT_EQ(pa, pb);                // bit for bit
  std::filesystem::remove_all(dir);
}

TEST(DemRunMode, RefusesATimeStepAboveTheCriticalFraction) {
  const auto dir = std::filesystem::temp_directory_path() / "kiln_dem_run_dt_test";
  std::filesystem::create_directories(dir);
  std::string text = kScene;
  text.replace(text.find("time_step_s = 2e-5"), 18, "time_step_s = 1e-4");  // 41% of the Rayleigh step
  const auto scene = dir / "s.toml";
  std::ofstream(scene) << text;
  RunOptions o{scene, dir / "out", 1, true, {}};
  try {
    run_dem(SceneFile::load(scene), o);
    ADD_FAILURE() << "a step above the limit was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("time_step_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allow_large_time_step"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kiln::particles
