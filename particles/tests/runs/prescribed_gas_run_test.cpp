// The prescribed_gas run mode end to end: files, columns, units, books; and the errors a user sees
// for bad scenes (file, line, key and what was expected).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "kiln/io/hdf5.hpp"
#include "kiln/testing/error_of.hpp"
#include "kiln/scene/scene_error.hpp"
#include "kiln/properties/water.hpp"
#include "runs/run_modes.hpp"
#include "support/droplet_oracle.hpp"

namespace kiln::particles {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"([run]
mode = "prescribed_gas"
end_time_s = 60.0
window_s = 1.0
output_interval_s = 10.0

[prescribed_gas]
temperature_K = 373.15
slip_speed_m_per_s = 1.0

[[prescribed_gas.schedule]]
time_s = 30.0
temperature_K = 393.15

[particles]
count = 20
diameter_m = { distribution = "uniform", min = 2e-3, max = 4e-3 }
temperature_K = 293.15
moisture_dry_basis = 0.3

[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
porosity = 0.5
critical_moisture_dry_basis = 0.15

[heat_transfer]
model = "ranz_marshall"

[drying]
model = "receding_core"
crust_porosity = 0.4
)";

struct RunFolder {
  fs::path dir;
  explicit RunFolder(const std::string& scene_text) {
    // One folder per test and process, so parallel ctest runs never share one.
    dir = fs::temp_directory_path() / (std::string("kiln_run_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                                       std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "input.toml") << scene_text;
  }
  ~RunFolder() { fs::remove_all(dir); }
  int run() const {
    RunOptions o;
    o.scene_file = dir / "input.toml";
    o.output_dir = dir / "out";
    return run_prescribed_gas(SceneFile::load(o.scene_file), o);
  }
  std::string error_of_run() const {
    return kiln::testing::error_of([&] { (void)run(); });
  }
};

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(PrescribedGasRun, WritesTheDocumentedFilesWithUnits) {
  RunFolder folder(kScene);
  ASSERT_EQ(folder.run(), 0);
  const auto out = folder.dir / "out";
  EXPECT_TRUE(fs::exists(out / "scene.toml"));
  EXPECT_EQ(first_line(out / "summary.csv"),
            "time_s,T_mean_K,T_std_K,moisture_wb_mean,moisture_wb_std,drying_rate_kg_per_s,n_wet_surface,"
            "n_receding_core,n_dry,gas_temperature_K,gas_vapour_mass_fraction");
  auto file = h5::File::open_read(out / "particles.h5");
  std::vector<std::size_t> shape;
  const auto T = file.root().open_group("series").read_doubles("temperature_K", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{7, 20}));  // t = 0, 10, ..., 60 s
  EXPECT_EQ(file.root().read_doubles("time_s").back(), 60.0);
  EXPECT_GT(T.back(), 293.15);
}

TEST(PrescribedGasRun, ScheduleReachesTheParticles) {
  RunFolder folder(kScene);
  ASSERT_EQ(folder.run(), 0);
  std::ifstream in(folder.dir / "out" / "summary.csv");
  std::string line, last;
  while (std::getline(in, line)) last = line;
  // gas_temperature_K of the last row: the schedule's 393.15 K after t = 30 s.
  EXPECT_NE(last.find(",393.15,"), std::string::npos) << last;
}

TEST(PrescribedGasRun, TooMuchWaterForThePoresIsRejectedAtItsLine) {
  std::string scene = kScene;
  scene.replace(scene.find("moisture_dry_basis = 0.3"), 24, "moisture_dry_basis = 0.9");
  const std::string m = RunFolder(scene).error_of_run();
  EXPECT_NE(m.find("input.toml:19"), std::string::npos) << m;
  EXPECT_NE(m.find("more than its pores"), std::string::npos) << m;
}

TEST(PrescribedGasRun, MisspeltKeyIsRejectedWithASuggestion) {
  std::string scene = kScene;
  scene.replace(scene.find("crust_porosity"), 14, "crust_porosoty");
  const std::string m = RunFolder(scene).error_of_run();
  EXPECT_NE(m.find("input.toml:"), std::string::npos) << m;
  EXPECT_NE(m.find("is 'crust_porosoty' at"), std::string::npos) << m;
}

TEST(PrescribedGasRun, UnknownModelListsTheValidOnes) {
  std::string scene = kScene;
  scene.replace(scene.find("\"receding_core\""), 15, "\"receding\"");
  const std::string m = RunFolder(scene).error_of_run();
  EXPECT_NE(m.find("did you mean 'receding_core'"), std::string::npos) << m;
  EXPECT_NE(m.find("constant_rate"), std::string::npos) << m;
}

// Issue 13, item 12: a pure droplet (no solids) was made to give a moisture key that it then
// ignored (its water is set by its diameter). It needs none now, and one given is refused.
TEST(PrescribedGasRun, ADropletTakesNoMoistureKey) {
  std::string scene = kScene;
  scene.replace(scene.find("dry_density_kg_per_m3 = 1200.0"), 30, "dry_density_kg_per_m3 = 0.0");
  scene.replace(scene.find("\"receding_core\"\ncrust_porosity = 0.4"), 36, "\"constant_rate\"");
  scene.replace(scene.find("{ distribution = \"uniform\", min = 2e-3, max = 4e-3 }"), 52, "1e-3");  // dries in ~1000 s
  const std::string refused = RunFolder(scene).error_of_run();
  EXPECT_NE(refused.find("[particles] moisture_dry_basis: a pure droplet"), std::string::npos) << refused;
  scene.erase(scene.find("moisture_dry_basis = 0.3\n"), 25);
  EXPECT_EQ(RunFolder(scene).run(), 0);
}

TEST(PrescribedGasRun, ScheduleOutOfOrderIsRejected) {
  std::string scene = kScene;
  scene.replace(scene.find("time_s = 30.0"), 13, "time_s = -1.0");
  const std::string m = RunFolder(scene).error_of_run();
  EXPECT_NE(m.find("time_s"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 1e+09]"), std::string::npos) << m;  // quantity::time_s
}

// Issue 13, item 1, as the user ran it: a pure droplet that dries out in the run. Before, moisture went
// NaN after dry-out, the regime stayed 0, the drying rate was -nan, every book nan, and exit 0.
TEST(PrescribedGasRun, PureDropletThatDriesOutLeavesFiniteOutputsAndClosedBooks) {
  RunFolder folder(R"([run]
mode = "prescribed_gas"
end_time_s = 3.0
window_s = 0.01
output_interval_s = 0.01
[prescribed_gas]
temperature_K = 293.15
relative_humidity = 0.025
[particles]
count = 1
diameter_m = 49.2e-6
temperature_K = 293.15
[material]
dry_density_kg_per_m3 = 0.0
[heat_transfer]
model = "ranz_marshall"
[mass_transfer]
vapour_diffusivity = "fuller"
[drying]
model = "constant_rate"
[integrator]
model = "cvode"
rtol = 1e-8
)");
  ASSERT_EQ(folder.run(), 0);
  const auto out = folder.dir / "out";
  auto rows_of = [](const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  };
  const auto summary = rows_of(out / "summary.csv"), ledger = rows_of(out / "ledger.csv");
  ASSERT_EQ(summary.size(), 301u);
  for (const auto& rows : {summary, ledger})
    for (const auto& row : rows)
      for (double x : row) ASSERT_TRUE(std::isfinite(x)) << "a value in summary.csv or ledger.csv is not finite";
  // The droplet is gone at the first row that counts no particle; from there every row counts none,
  // averages none (0) and dries nothing.
  std::size_t gone = 0;
  while (gone < summary.size() && summary[gone][6] + summary[gone][7] + summary[gone][8] > 0) ++gone;
  ASSERT_LT(gone, summary.size()) << "the droplet never evaporated";
  for (std::size_t r = gone + 1; r < summary.size(); ++r) {
    EXPECT_EQ(summary[r][1], 0.0);  // T_mean_K
    EXPECT_EQ(summary[r][5], 0.0);  // drying_rate_kg_per_s
  }
  // The d^2 law from the wet bulb (support/droplet_oracle.hpp); this droplet starts at the gas
  // temperature and evaporates faster for the 0.1 s it takes to cool down: within 2 %.
  const testing::DSquaredLaw law{293.15, 101325.0, 0.025 * water::saturation_pressure(293.15)};
  EXPECT_NEAR(summary[gone][0], law.lifetime_s(49.2e-6), 0.02 * law.lifetime_s(49.2e-6));
  // The books close: the last ledger row's residuals against the water and energy exchanged.
  const auto& last = ledger.back();  // time, dH, Q_gas, Q_ext, H_vap, residual, water lost, vapour, residual
  EXPECT_LT(std::abs(last[5]), 1e-9 * (std::abs(last[2]) + std::abs(last[4])));
  EXPECT_LT(std::abs(last[8]), 1e-9 * last[7]);
  EXPECT_GT(last[7], 0.0);
  auto file = h5::File::open_read(out / "particles.h5");
  const auto series = file.root().open_group("series");
  EXPECT_EQ(series.read_doubles("regime").back(), 3.0) << "regime 3: evaporated";
  EXPECT_EQ(series.read_doubles("temperature_K").back(), 293.15) << "the gas it went into";
  EXPECT_EQ(series.read_doubles("moisture_kg").back(), 0.0);
}

}  // namespace
}  // namespace kiln::particles
