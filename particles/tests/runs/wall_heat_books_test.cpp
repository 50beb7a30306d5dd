// Issue 13, item 5: wall heat is a book of its own. A hot drum (static or turning) heats the beads
// through the contacts; the particles' energy book (their enthalpy changes by what they received)
// and the wall heat book (what they received through contacts is what the walls gave: pair contacts
// cancel) close to round-off, in the dem mode too (ledger.csv; before, no book recorded it). A
// particle that leaves through an outlet inside a window takes the contact heat of that window along.
// A book that does not close names itself and every one of its terms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "runs/run_modes.hpp"
#include "runs/thermal_ledger.hpp"
#include "support/drying_scene.hpp"
#include "support/dem_box_scene.hpp"
#include "support/hot_drum_scene.hpp"

namespace kiln::particles {
namespace {

namespace fs = std::filesystem;

std::map<std::string, double> last_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::map<std::string, double> row;
  std::stringstream names(header), values(last);
  for (std::string n, v; std::getline(names, n, ',') && std::getline(values, v, ',');) row[n] = std::stod(v);
  return row;
}

// Runs a dem-mode scene in its own folder; returns the exit status and the last ledger row.
std::pair<int, std::map<std::string, double>> run_dem_scene(const std::string& scene, const std::string& name) {
  const auto dir = fs::temp_directory_path() / fmt::format("kiln_wall_books_{}_{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << scene;
  RunOptions o{dir / "scene.toml", dir / "out", 1, false, {}};
  const int code = run_dem(SceneFile::load(o.scene_file), o);
  auto row = fs::exists(dir / "out" / "ledger.csv") ? last_row(dir / "out" / "ledger.csv") : std::map<std::string, double>{};
  fs::remove_all(dir);
  return {code, row};
}

void expect_closed(const std::map<std::string, double>& row, const std::string& what) {
  ASSERT_TRUE(row.count("external_heat_J")) << what << ": no ledger.csv";
  const double received = row.at("external_heat_J");
  EXPECT_GT(received, 0.0) << what << ": the hot wall heats the beads";
  EXPECT_LT(std::abs(row.at("energy_residual_J")), 1e-12 * received) << what;
  EXPECT_LT(std::abs(row.at("wall_heat_residual_J")), 1e-12 * received) << what;
  EXPECT_NEAR(row.at("wall_heat_out_J"), received, 1e-12 * received) << what;
  EXPECT_NEAR(row.at("particle_enthalpy_change_J"), received, 1e-12 * received) << what;
}

const char* kRun = "[run]\nmode = \"dem\"\nend_time_s = 0.2\nwindow_s = 0.01\noutput_interval_s = 0.1\n";

TEST(WallHeatBooks, HotDrumStaticAndTurningCloseInTheDemMode) {
  for (const double omega : {0.0, 3.0})
    for (const char* model : {"wall_conduction", "chaudhuri"}) {
      const auto [code, row] = run_dem_scene(kRun + testing::hot_drum_tables(omega, model), model);
      const std::string what = fmt::format("{} at {} rad/s", model, omega);
      EXPECT_EQ(code, 0) << what;
      expect_closed(row, what);
    }
}

// Beads sliding over a hot floor leave through an outlet at any sub-step of a window, with the heat
// they received in it so far: lost from the books, it showed as a wall heat leak of 1.2e-2.
TEST(WallHeatBooks, BeadsLeavingThroughAnOutletTakeTheirWindowsContactHeat) {
  const std::string scene = std::string(kRun) + testing::soft_beads(0.1) + testing::hot_floor(500.0, 50.0) + R"(
[[insertion]]
type = "pack"
count = 25
diameter_m = 4e-3
temperature_K = 300.0
velocity_m_per_s = [0.3, 0, 0]
region = {shape = "box", min_m = [0.0, 0.0, 0.0], max_m = [0.04, 0.02, 0.006]}
[[outlets]]
region = {shape = "plane", point_m = [0.05, 0, 0], normal = [1, 0, 0]}
[contact_heat]
model = "chaudhuri"
)";
  const auto [code, row] = run_dem_scene(scene, "outlet");
  EXPECT_EQ(code, 0);
  expect_closed(row, "outlet");
  EXPECT_LT(row.at("particles"), 25.0) << "some beads left";
}

// A book broken on purpose: a particle booked as removed that is still there (the energy book), and
// walls said to have given half of what the particles received (the wall heat book).
TEST(WallHeatBooks, ABrokenBookNamesItselfAndEveryTerm) {
  testing::DryingSceneOptions o;
  o.drying = "";
  ThermalCore core(testing::drying_scene(o));
  core.append({3e-3, 300.0, 0.0});
  core.append({3e-3, 320.0, 0.0});
  ThermalLedger ledger(core);
  const std::vector<double> heat_W{0.5, 0.25};
  std::vector<GasSample> gas(2);
  core.advance(0.0, 1.0, gas, heat_W);
  ledger.add_window(core, 0.75);
  EXPECT_EQ(ledger.close(core, 0.75).verdict(1e-8), "") << "the books close as they are";
  const std::string walls = ledger.close(core, 0.375).verdict(1e-8);
  EXPECT_EQ(walls.find("particle energy"), std::string::npos) << walls;
  EXPECT_NE(walls.find("wall heat leaks: contact and wall heat the particles received 0.75 J, but heat the walls "
                       "gave 0.375 J (relative residual"),
            std::string::npos)
      << walls;
  ledger.record_removal(core, 1);
  const std::string energy = ledger.close(core).verdict(1e-8);
  EXPECT_NE(energy.find("particle energy leaks: enthalpy change "), std::string::npos) << energy;
  for (const char* term : {"heat from gas", "contact and wall heat 0.75 J", "vapour enthalpy"})
    EXPECT_NE(energy.find(term), std::string::npos) << term << " in: " << energy;
  const std::string both = ledger.close(core, 0.375).verdict(1e-8);
  EXPECT_NE(both.find("); wall heat leaks"), std::string::npos) << both;
  EXPECT_NE(both.back(), ';') << both;
  EXPECT_EQ(both.back(), ')') << both;
}

}  // namespace
}  // namespace kiln::particles
