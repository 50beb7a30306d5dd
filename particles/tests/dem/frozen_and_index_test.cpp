// [dem] frozen_after_s: a settling bed stops for good (positions bit for bit, velocities zero) while
// its contact heat goes on; the XDMF index grows by one frame per snapshot and stays a complete
// index, also across a continued run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "dem/snapshot_writer.hpp"
#include "dem_test_support.hpp"
#include "kiln/io/hdf5.hpp"
#include "kiln/scene/scene_file.hpp"
#include "kiln/testing/run_table.hpp"
#include "runs/run_modes.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles::dem {
namespace {

std::filesystem::path fresh_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FrozenDem, FallingSphereStopsWhereItIsAndStaysThere) {
  DemSystem dem(testing::settings(1e-5, {0, 0, -9.81}),
                testing::contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 1e3\n"
                                       "restitution = 0.8\nfriction = 0.3\n"));
  dem.add({{0, 0, 0}, {0.1, 0, 0}, {}, 1e-3, testing::sphere_mass(1e-3, 880), 294.15});
  for (int k = 0; k < 100; ++k) dem.step();
  EXPECT_LT(dem.velocity(0).z, 0.0);
  dem.freeze();
  const Vec3 x = dem.position(0);
  for (int k = 0; k < 100; ++k) dem.step();
  EXPECT_EQ(dem.position(0).x, x.x);
  EXPECT_EQ(dem.position(0).z, x.z);
  EXPECT_EQ(dem.velocity(0).z, 0.0);
  EXPECT_EQ(dem.velocity(0).x, 0.0);
  EXPECT_NEAR(dem.time(), 200e-5, 1e-15);
}

// A bed poured and frozen at 0.01 s: every snapshot from then on has the same positions, and the
// ones before do not; the run's books close (the contact heat went on: chaudhuri with a hot floor).
TEST(FrozenDem, SceneKeyFreezesTheBedAndContactHeatGoesOn) {
  const auto dir = fresh_dir("kiln_frozen_dem");
  const std::string scene_text =
      kiln::testing::run_table("dem", 0.02, 0.001, "output_interval_s = 0.005\n") +
      particles::testing::dem_table("2e-5", "frozen_after_s = 0.01\n") +
      "[material]\ndry_density_kg_per_m3 = 2500\nsolid_conductivity_W_per_mK = 1.0\n"
      "solid_heat_capacity_J_per_kgK = 800\n" +
      particles::testing::soft_hertz_mindlin(0.5, 0.4) + particles::testing::hot_floor(400, 10.0) +
      particles::testing::pack(60, "0.003", {0.02, 0.02, 0.02}) + "[contact_heat]\nmodel = \"gas_gap\"\nsolid_contact = \"chaudhuri\"\n";
  std::ofstream(dir / "s.toml") << scene_text;
  RunOptions o{dir / "s.toml", dir / "out", 1, false, {}};
  ASSERT_EQ(run_dem(SceneFile::load(dir / "s.toml"), o), 0);  // 0: the books closed
  auto f = h5::File::open_read(dir / "out" / "particles.h5");
  const auto snaps = f.root().open_group("snapshots");
  auto positions = [&](int k) { return snaps.open_group(fmt::format("{:06d}", k)).read_doubles("position_m"); };
  auto temperatures = [&](int k) { return snaps.open_group(fmt::format("{:06d}", k)).read_doubles("temperature_K"); };
  EXPECT_NE(positions(1), positions(2));  // 0.005 s and 0.01 s: still falling
  EXPECT_EQ(positions(2), positions(3));  // frozen from 0.01 s on
  EXPECT_EQ(positions(3), positions(4));
  double warmer = 0;
  for (std::size_t i = 0; i < temperatures(4).size(); ++i) warmer += temperatures(4)[i] - temperatures(3)[i];
  EXPECT_GT(warmer, 0.0);  // the floor goes on heating the frozen bed
  std::filesystem::remove_all(dir);
}

// A dem run with contact heat continued from its restart file ends as the uninterrupted run does,
// temperatures and positions bit for bit, and its books close.
TEST(DemRestart, WithContactHeatContinuesBitForBit) {
  const auto dir = fresh_dir("kiln_dem_restart_heat");
  auto scene = [](double end_s, const std::string& restart) {
    return kiln::testing::run_table("dem", end_s, 0.001, "output_interval_s = 0.005\n") +
           particles::testing::dem_table("2e-5", restart) +
           "[material]\ndry_density_kg_per_m3 = 2500\nsolid_conductivity_W_per_mK = 1.0\n"
           "solid_heat_capacity_J_per_kgK = 800\n" +
           particles::testing::soft_hertz_mindlin(0.5, 0.4) + particles::testing::hot_floor(400, 10.0) +
           particles::testing::pack(60, "0.003", {0.02, 0.02, 0.02}) +
           "[contact_heat]\nmodel = \"gas_gap\"\nsolid_contact = \"chaudhuri\"\n";
  };
  auto run = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / (name + ".toml")) << text;
    RunOptions o{dir / (name + ".toml"), dir / name, 1, false, {}};
    return run_dem(SceneFile::load(dir / (name + ".toml")), o);
  };
  ASSERT_EQ(run("a", scene(0.02, "restart_interval_s = 0.01\n")), 0);
  ASSERT_EQ(run("mid", scene(0.01, "restart_interval_s = 0.01\n")), 0);
  std::filesystem::copy_file(dir / "mid" / "restart.h5", dir / "mid.h5");
  ASSERT_EQ(run("b", scene(0.02, "restart_from = \"mid.h5\"\n")), 0);  // 0: its books closed too
  auto last = [&](const std::string& name, const char* field) {
    auto f = h5::File::open_read(dir / name / "particles.h5");
    const auto snaps = f.root().open_group("snapshots");
    std::string group;
    for (int k = 0; snaps.has(fmt::format("{:06d}", k)); ++k) group = fmt::format("{:06d}", k);
    return snaps.open_group(group).read_doubles(field);
  };
  EXPECT_EQ(last("a", "temperature_K"), last("b", "temperature_K"));
  EXPECT_EQ(last("a", "position_m"), last("b", "position_m"));
  std::filesystem::remove_all(dir);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SnapshotIndex, GrowsByOneFramePerSnapshotAndStaysComplete) {
  DemSystem dem(testing::settings(1e-5), testing::contact_model("model = \"linear_spring_dashpot\"\n"
                                                                "normal_stiffness_N_per_m = 1e3\nrestitution = 0.8\n"
                                                                "friction = 0.3\n"));
  dem.add({{0, 0, 0}, {1, 0, 0}, {}, 1e-3, testing::sphere_mass(1e-3, 880), 294.15});
  const auto dir = fresh_dir("kiln_snapshot_index");
  const std::string frame = "<Grid Name=\"particles\" GridType=\"Uniform\">";
  std::vector<std::size_t> sizes;
  {
    SnapshotWriter w(dir);
    for (int k = 0; k < 3; ++k) {
      dem.step();
      w.write(dem);
      const std::string x = read_text(dir / "particles.xmf");
      EXPECT_EQ(count_of(x, frame), static_cast<std::size_t>(k + 1));
      EXPECT_EQ(count_of(x, "</Xdmf>"), 1u);
      EXPECT_TRUE(x.ends_with("  </Grid>\n </Domain>\n</Xdmf>\n"));
      EXPECT_NE(x.find(fmt::format("<Time Value=\"{:.9g}\"/>", dem.time())), std::string::npos);
      sizes.push_back(x.size());
    }
  }
  EXPECT_EQ(sizes[2] - sizes[1], sizes[1] - sizes[0]);  // each snapshot adds its frame, nothing else
  {
    SnapshotWriter w(dir, "particles", true);  // a continued run
    dem.step();
    w.write(dem);
  }
  const std::string x = read_text(dir / "particles.xmf");
  EXPECT_EQ(count_of(x, frame), 4u);
  EXPECT_EQ(count_of(x, "<?xml"), 1u);
  EXPECT_NE(x.find("/snapshots/000003/position_m"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// [dem] output_contacts: the snapshot holds each touching pair and wall contact with its overlap
// (oracle: the geometry of the positions written beside it) and its elastic normal force (K_n times
// the overlap for the linear spring), and each particle's total force.
TEST(ContactOutput, SnapshotsHoldOverlapsAndNormalForces) {
  const double k_n = 1e3, r = 1e-3, delta = 2e-5;
  DemSystem dem(testing::settings(1e-6),
                testing::contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 1000\n"
                                       "restitution = 0.8\nfriction = 0.3\n"),
                testing::floor_at(0.0));
  dem.set_contact_output(true);
  dem.add({{0, 0, r - delta}, {}, {}, r, testing::sphere_mass(r, 880), 294.15});           // on the floor
  dem.add({{0, 0, 3 * r - 2 * delta}, {}, {}, r, testing::sphere_mass(r, 880), 294.15});  // on the first
  dem.add({{0.01, 0, 0.01}, {}, {}, r, testing::sphere_mass(r, 880), 294.15});            // alone
  dem.step();
  const auto dir = fresh_dir("kiln_contact_output");
  {
    SnapshotWriter w(dir);
    w.write(dem);
  }
  auto f = h5::File::open_read(dir / "particles.h5");
  const auto g = f.root().open_group("snapshots").open_group("000000");
  const auto c = g.open_group("contacts");
  const auto x = g.read_doubles("position_m");
  const auto overlap = c.read_doubles("pair_overlap_m");
  const auto fn = c.read_doubles("pair_normal_force_N");
  ASSERT_EQ(overlap.size(), 1u);
  EXPECT_NEAR(overlap[0], 2 * r - (x[5] - x[2]), 1e-15);
  EXPECT_NEAR(fn[0], k_n * overlap[0], 1e-9 * fn[0]);
  const auto w_overlap = c.read_doubles("wall_overlap_m");
  const auto w_fn = c.read_doubles("wall_normal_force_N");
  ASSERT_EQ(w_overlap.size(), 1u);
  EXPECT_NEAR(w_overlap[0], r - x[2], 1e-15);
  EXPECT_NEAR(w_fn[0], k_n * w_overlap[0], 1e-9 * w_fn[0]);
  EXPECT_EQ(g.read_doubles("force_N").size(), 9u);
  const std::string index = read_text(dir / "particles.xmf");
  EXPECT_NE(index.find("Attribute Name=\"force_N\" AttributeType=\"Vector\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kiln::particles::dem
