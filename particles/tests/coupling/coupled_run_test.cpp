// The coupled run mode against an in-process fluid peer that serves a uniform gas:
//  - a fixed particle's temperature and moisture histories equal the prescribed_gas mode's with
//    the same gas (that mode is itself tested against analytical solutions);
//  - what the peer receives, integrated over cells and windows, equals what the particles exchanged
//    (ledger.csv, particle side) for heat, vapour, its enthalpy and drag momentum, with moving DEM
//    particles, in the serial and the parallel scheme;
//  - a scene without drying exchanges no vapour field, one without heat transfer no heat;
//  - a peer that dies mid-window ends the run within seconds with a BridgeError naming it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <future>
#include <map>
#include <sstream>

#include "kiln/bridge/error.hpp"
#include "kiln/io/hdf5.hpp"
#include "kiln/properties/humid_air.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"
#include "runs/run_modes.hpp"
#include "support/hot_drum_scene.hpp"
#include "support/dem_box_scene.hpp"
#include "support/uniform_gas_peer.hpp"
#include "kiln/testing/run_table.hpp"

namespace kiln::particles {
namespace {

namespace fs = std::filesystem;
using testing::PeerReport;
using testing::UniformGas;

const char* kThermal = R"(
[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
porosity = 0.5
critical_moisture_dry_basis = 0.15
solid_conductivity_W_per_mK = 0.5

[heat_transfer]
model = "ranz_marshall"

[integrator]
model = "cvode"
rtol = 1e-10
)";

const char* kDrying = R"(
[drying]
model = "receding_core"
crust_porosity = 0.4
)";

const char* kCoupling = R"(
[coupling]
heartbeat_s = 0.2
peer_timeout_s = 3.0
stall_timeout_s = 60.0
connect_timeout_s = 30.0
)";

struct Folder {
  fs::path dir;
  Folder() {
    dir = fs::temp_directory_path() /
          fmt::format("kiln_cpl_{}_{}", ::testing::UnitTest::GetInstance()->current_test_info()->name(), ::getpid());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Folder() { fs::remove_all(dir); }
  [[nodiscard]] RunOptions options(const std::string& scene, const std::string& name) const {
    std::ofstream(dir / (name + ".toml")) << scene;
    return {dir / (name + ".toml"), dir / name, 1, false, {}};
  }
  [[nodiscard]] std::string endpoint(const std::string& name) const { return "ipc://" + (dir / name / "kiln-bridge.sock").string(); }
};

using Table = std::map<std::string, std::vector<double>>;

Table read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream s(line); std::getline(s, line, ',');) names.push_back(line);
  Table t;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    for (const auto& n : names) {
      std::string cell;
      std::getline(s, cell, ',');
      t[n].push_back(std::stod(cell));
    }
  }
  return t;
}

// Runs the coupled scene against the uniform-gas peer; returns the run's exit code and the peer's report.
std::pair<int, PeerReport> run_against_peer(const Folder& f, const std::string& scene, const std::string& name,
                                            const bridge::CartesianBlock& cells, const UniformGas& gas) {
  auto peer = std::async(std::launch::async, [&] { return testing::serve_uniform_gas(f.endpoint(name), cells, gas); });
  const auto options = f.options(scene, name);
  int code = -1;
  try {
    code = run_coupled(SceneFile::load(options.scene_file), options);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  return {code, peer.get()};
}

TEST(CoupledRun, FixedParticleInUniformGasDriesLikeThePrescribedGasMode) {
  Folder f;
  const std::string particles = R"(
[particles]
count = 1
diameter_m = 3e-3
temperature_K = 293.15
moisture_dry_basis = 0.3
)";
  const std::string run = "[run]\nend_time_s = 240.0\nwindow_s = 1.0\noutput_interval_s = 4.0\n";
  const std::string coupled = std::string(run) + "mode = \"coupled\"\n" + kCoupling + particles +
                              "positions_m = [0.012, 0.007, 0.013]\n" + kThermal + kDrying;
  const std::string prescribed = std::string(run) + "mode = \"prescribed_gas\"\n" + particles + kThermal + kDrying +
                                 "[prescribed_gas]\ntemperature_K = 373.15\nvapour_mass_fraction = 0.004\n"
                                 "slip_speed_m_per_s = 1.5\n";
  const auto cells = bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {3, 2, 2});  // a flow-through box
  UniformGas gas;
  gas.vapour_mass_fraction = 0.004;
  gas.velocity[0] = 1.5;
  const auto [code, peer] = run_against_peer(f, coupled, "coupled", cells, gas);
  ASSERT_EQ(code, 0) << peer.error;
  ASSERT_EQ(peer.windows, 240);
  const auto o = f.options(prescribed, "prescribed");
  ASSERT_EQ(run_prescribed_gas(SceneFile::load(o.scene_file), o), 0);
  const auto a = read_csv(f.dir / "coupled" / "summary.csv"), b = read_csv(f.dir / "prescribed" / "summary.csv");
  ASSERT_EQ(a.at("time_s"), b.at("time_s"));
  double worst_T = 0, worst_X = 0;
  for (std::size_t r = 0; r < a.at("time_s").size(); ++r) {
    if (r > 0) {
      EXPECT_NEAR(a.at("gas_temperature_K")[r], 373.15, 1e-12) << r;
    }
    worst_T = std::max(worst_T, std::abs(a.at("T_mean_K")[r] - b.at("T_mean_K")[r]) / b.at("T_mean_K")[r]);
    worst_X = std::max(worst_X, std::abs(a.at("moisture_wb_mean")[r] - b.at("moisture_wb_mean")[r]));
  }
  // Identical physics; what differs is the last bit of the interpolated gas (weights summing to 1 in
  // floating point), which moves CVODE's adaptive steps: differences scale with rtol (1e-10 here).
  EXPECT_LT(worst_T, 1e-8) << "relative temperature difference";
  EXPECT_LT(worst_X, 1e-8) << "wet-basis moisture difference";
  // The run went through all three periods: it ends warmer than the wet bulb and drier.
  EXPECT_LT(a.at("moisture_wb_mean").back(), 0.5 * a.at("moisture_wb_mean").front());
  std::printf("coupled vs prescribed_gas over %zu rows: temperature %.2e relative, moisture %.2e\n",
              a.at("time_s").size(), worst_T, worst_X);
}

std::string dem_scene(const std::string& scheme) {
  return kiln::testing::run_table("coupled", 0.024, 0.004) + fmt::format(R"(
[coupling]
scheme = "{scheme}"
heartbeat_s = 0.2
peer_timeout_s = 3.0
stall_timeout_s = 60.0
[dem]
time_step_s = 2e-5
{contact}{walls}{pack}[drag]
model = "huilin_gidaspow"
[[zones]]
name = "bottom"
min_m = [0, 0, 0]
max_m = [0.02, 0.02, 0.01]
)",
                     fmt::arg("scheme", scheme), fmt::arg("contact", testing::soft_hertz_mindlin(0.5, 0.4)),
                     fmt::arg("walls", testing::box_walls({0.02, 0.02, 0.04})),
                     fmt::arg("pack", testing::pack(80, R"({ distribution = "uniform", min = 2.5e-3, max = 3.5e-3 })",
                                                    {0.02, 0.02, 0.03}, "temperature_K = 300.0\nmoisture_dry_basis = 0.2\n"))) +
         kThermal + kDrying;
}

void expect_peer_received_what_particles_exchanged(const PeerReport& peer, const Table& ledger, std::size_t row) {
  auto close = [](double a, double b, double scale, const char* what) {
    EXPECT_LE(std::abs(a - b), 1e-10 * std::max({std::abs(a), std::abs(b), scale})) << what << ": " << a << " vs " << b;
  };
  const double heat = -ledger.at("heat_from_gas_J")[row];
  close(peer.heat_J, heat, 0.0, "heat into the gas");
  close(peer.vapour_kg, ledger.at("vapour_released_kg")[row], 0.0, "vapour");
  close(peer.vapour_enthalpy_J, ledger.at("vapour_enthalpy_J")[row], 0.0, "vapour enthalpy");
  const double imp[3] = {ledger.at("drag_impulse_x_Ns")[row], ledger.at("drag_impulse_y_Ns")[row],
                         ledger.at("drag_impulse_z_Ns")[row]};
  const double scale = std::abs(imp[0]) + std::abs(imp[1]) + std::abs(imp[2]);
  for (int k = 0; k < 3; ++k) close(peer.momentum[k], -imp[k], scale, "drag momentum");
  EXPECT_LT(heat, 0.0) << "hot gas, cold particles: the heat into the gas is negative";
}

TEST(CoupledRun, PeerReceivesExactlyWhatMovingParticlesExchanged) {
  const auto cells = bridge::make_block({0, 0, 0}, {5e-3, 5e-3, 5e-3}, {4, 4, 8});
  UniformGas gas;
  gas.velocity[0] = 0.0, gas.velocity[2] = 1.2;  // upward through the bed
  for (const std::string scheme : {"serial", "parallel"}) {
    Folder f;
    const auto [code, peer] = run_against_peer(f, dem_scene(scheme), scheme, cells, gas);
    ASSERT_EQ(code, 0) << scheme << ": " << peer.error;
    EXPECT_EQ(peer.windows, 6);
    const auto ledger = read_csv(f.dir / scheme / "ledger.csv");
    ASSERT_EQ(ledger.at("time_s").size(), 6u);
    // Serial: all 6 windows' sources reached the fluid; parallel: the first 5 (lagged by one window).
    const std::size_t row = scheme == "serial" ? 5 : 4;
    expect_peer_received_what_particles_exchanged(peer, ledger, row);
    EXPECT_GT(ledger.at("drag_impulse_z_Ns")[row], 0.0) << "upward gas pushes the particles up";
    EXPECT_TRUE(fs::exists(f.dir / scheme / "particles.xmf"));
    const auto zones = read_csv(f.dir / scheme / "summary.csv");
    EXPECT_EQ(zones.at("time_s").size(), 7u);
    EXPECT_TRUE(fs::exists(f.dir / scheme / "zones.csv"));
  }
}

TEST(CoupledRun, OnlyTheFieldsTheModelsNeedAreExchanged) {
  const auto cells = bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {2, 2, 2});
  auto names = [](const std::vector<bridge::FieldSpec>& fields) {
    std::vector<std::string> n;
    for (const auto& f : fields) n.push_back(f.name);
    return n;
  };
  using V = std::vector<std::string>;
  const std::string base = std::string("[run]\nmode = \"coupled\"\nend_time_s = 2.0\nwindow_s = 1.0\n") + kCoupling +
                           "[particles]\ncount = 4\ndiameter_m = 2e-3\ntemperature_K = 300.0\n"
                           "region_min_m = [0.002, 0.002, 0.002]\nregion_max_m = [0.018, 0.018, 0.018]\n";
  // The per-particle series of the fixed particles: temperature always, moisture only with drying.
  auto series_has = [](const Folder& f, const std::string& run, const std::string& dataset) {
    return h5::File::open_read(f.dir / run / "particles.h5").root().open_group("series").has(dataset);
  };
  {  // heating without drying: no vapour field either way, no moisture in the outputs
    Folder f;
    const auto [code, peer] = run_against_peer(f, base + kThermal, "heat", cells, UniformGas{});
    ASSERT_EQ(code, 0) << peer.error;
    EXPECT_EQ(names(peer.schema.controller_writes), (V{"solid_volume_fraction", "heat_source"}));
    EXPECT_EQ(names(peer.schema.fluid_writes), (V{"gas_velocity", "gas_temperature", "gas_pressure"}));
    EXPECT_TRUE(series_has(f, "heat", "temperature_K"));
    for (const char* d : {"moisture_kg", "moisture_wet_basis", "regime"}) EXPECT_FALSE(series_has(f, "heat", d)) << d;
  }
  {  // the same particles drying: the vapour fields and the moisture series appear
    Folder f;
    const auto [code, peer] =
        run_against_peer(f, base + "moisture_dry_basis = 0.2\n" + kThermal + kDrying, "dry", cells, UniformGas{});
    ASSERT_EQ(code, 0) << peer.error;
    EXPECT_EQ(names(peer.schema.controller_writes),
              (V{"solid_volume_fraction", "heat_source", "vapour_source", "vapour_enthalpy_source"}));
    for (const char* d : {"moisture_kg", "moisture_wet_basis", "regime"}) EXPECT_TRUE(series_has(f, "dry", d)) << d;
  }
  {  // a fixed bed with drag only: no thermal field, no temperature read
    Folder f;
    const auto [code, peer] =
        run_against_peer(f, base + "placement = \"lattice\"\n[drag]\nmodel = \"gidaspow\"\n", "drag", cells, UniformGas{});
    ASSERT_EQ(code, 0) << peer.error;
    EXPECT_EQ(names(peer.schema.controller_writes), (V{"solid_volume_fraction", "drag_coefficient", "drag_momentum_explicit"}));
    EXPECT_EQ(names(peer.schema.fluid_writes), (V{"gas_velocity", "gas_density", "gas_viscosity"}));
    // Four fixed particles in a gas at 1 m/s: the gas loses 2 windows x 4 x beta x 1 m/s x 1 s of x momentum.
    EXPECT_LT(peer.momentum[0], 0.0);
    EXPECT_NEAR(peer.momentum[1], 0.0, 1e-18);
  }
}

// Issue 13, item 1 in a coupled run: fixed droplets that evaporate keep their slots (regime 3, no
// drag, no volume; droplets cannot move: the DEM needs solids), the outputs stay finite, the books
// close and the peer receives what the droplets released.
const std::string kDroplets = std::string("[run]\nmode = \"coupled\"\nend_time_s = 2.5\nwindow_s = 0.01\noutput_interval_s = 0.1\n") +
                              kCoupling + R"(
[material]
dry_density_kg_per_m3 = 0.0
[heat_transfer]
model = "ranz_marshall"
[drying]
model = "constant_rate"
[drag]
model = "gidaspow"
[integrator]
model = "cvode"
rtol = 1e-8
[particles]
count = 3
diameter_m = 49.2e-6
temperature_K = 293.15
region_min_m = [0.002, 0.002, 0.002]
region_max_m = [0.018, 0.018, 0.018]
)";

TEST(CoupledRun, EvaporatedDropletsLeaveFiniteOutputsAndClosedBooks) {
  const auto cells = bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {2, 2, 2});
  UniformGas gas;
  gas.temperature_K = 293.15;
  gas.vapour_mass_fraction = humid_air::vapour_mass_fraction_at(293.15, 101325.0, 0.025);
  gas.velocity[0] = 0.0;
  Folder f;
  const auto [code, peer] = run_against_peer(f, kDroplets, "droplets", cells, gas);
  ASSERT_EQ(code, 0) << peer.error;
  const auto summary = read_csv(f.dir / "droplets" / "summary.csv"), ledger = read_csv(f.dir / "droplets" / "ledger.csv");
  for (const auto* table : {&summary, &ledger})
    for (const auto& [column, values] : *table)
      for (double x : values) ASSERT_TRUE(std::isfinite(x)) << column << " is not finite";
  // The d^2 law gives 2.03 s: by 2.5 s every droplet is gone, nothing is left to count or average.
  EXPECT_EQ(summary.at("n_wet_surface").back() + summary.at("n_dry").back(), 0.0);
  EXPECT_EQ(summary.at("T_mean_K").back(), 0.0);
  const double vapour = ledger.at("vapour_released_kg").back();
  EXPECT_NEAR(vapour, 3 * water::saturated_liquid_density(293.15) * constants::pi / 6 * std::pow(49.2e-6, 3),
              1e-12 * vapour);
  EXPECT_LT(std::abs(ledger.at("water_residual_kg").back()), 1e-12 * vapour);
  EXPECT_LT(std::abs(ledger.at("energy_residual_J").back()), 1e-9 * std::abs(ledger.at("vapour_enthalpy_J").back()));
  expect_peer_received_what_particles_exchanged(peer, ledger, ledger.at("time_s").size() - 1);
  const auto regime = h5::File::open_read(f.dir / "droplets" / "particles.h5").root().open_group("series").read_doubles("regime");
  EXPECT_EQ(std::vector<double>(regime.end() - 3, regime.end()), std::vector<double>(3, 3.0)) << "regime 3: evaporated";
}

// Issue 13, item 5: a hot drum (static and turning) heating wet beads that also exchange heat and
// vapour with the gas. The wall heat was booked as W dT per window while CVODE's multistep history,
// straddling the jump of W between windows, integrated another amount: exit 3 with "energy leaks ...
// relative residual 3.58e-06" (a static drum: 5.8e-06). Now every book closes to round-off.
TEST(CoupledRun, HotDrumBooksCloseStaticAndTurning) {
  const auto cells = bridge::make_block({0, 0, 0}, {0.02, 0.03, 0.02}, {5, 1, 5});
  UniformGas gas;
  gas.temperature_K = 350.0;
  gas.velocity[0] = 0.0;
  for (const double omega : {0.0, 3.0}) {
    Folder f;
    const std::string name = omega > 0 ? "turning" : "static";
    const std::string scene = std::string("[run]\nmode = \"coupled\"\nend_time_s = 0.2\nwindow_s = 0.01\n") +
                              kCoupling + testing::hot_drum_tables(omega) +
                              "[heat_transfer]\nmodel = \"ranz_marshall\"\n[drying]\nmodel = \"constant_rate\"\n"
                              "[integrator]\nmodel = \"cvode\"\nrtol = 1e-6\n";
    const auto [code, peer] = run_against_peer(f, scene, name, cells, gas);
    EXPECT_EQ(code, 0) << name << ": " << peer.error;
    const auto ledger = read_csv(f.dir / name / "ledger.csv");
    const std::size_t last = ledger.at("time_s").size() - 1;
    auto at = [&](const char* column) { return ledger.at(column)[last]; };
    const double wall = at("external_heat_J"), scale = std::abs(at("heat_from_gas_J")) + wall + at("vapour_enthalpy_J");
    EXPECT_GT(wall, 0.0) << name;
    EXPECT_LT(std::abs(at("energy_residual_J")), 1e-12 * scale) << name;
    EXPECT_NEAR(at("wall_heat_out_J"), wall, 1e-12 * wall) << name << ": the walls gave what the beads received";
    expect_peer_received_what_particles_exchanged(peer, ledger, last);
  }
}

// A bed at fixed positions with gas-gap conduction (dem.md, "Contact heat of beds at fixed
// positions"): dry and wet beads in a row 50 um apart (cut-off 75 um) heat at different rates in the
// hot gas (the wet ones evaporate), the gas in their gaps evens their temperatures out (their spread stays below the run without contact heat),
// and every book closes (exit 0; the pair heat cancels in the external heat).
TEST(CoupledRun, FixedBedConductsThroughTheGasAndClosesItsBooks) {
  const auto cells = bridge::make_block({0, 0, 0}, {0.02, 0.01, 0.01}, {4, 2, 2});
  UniformGas gas;
  gas.temperature_K = 400.0;
  gas.velocity[0] = 0.5;
  double spread[2] = {0, 0};
  for (const bool conduct : {false, true}) {
    Folder f;
    const std::string name = conduct ? "conducting" : "insulated";
    const std::string scene = std::string("[run]\nmode = \"coupled\"\nend_time_s = 40.0\nwindow_s = 0.25\n"
                                          "output_interval_s = 10.0\n") + kCoupling +
                              "[particles]\ncount = 4\ntemperature_K = 300.0\nseed = 3\ndiameter_m = 0.003\n"
                              "moisture_dry_basis = { distribution = \"discrete\", values = [0.0, 0.3] }\n"
                              "positions_m = [0.004, 0.005, 0.005, 0.00705, 0.005, 0.005, 0.0101, 0.005, 0.005, "
                              "0.01315, 0.005, 0.005]\n" + kThermal + kDrying +
                              (conduct ? "[contact_heat]\nmodel = \"gas_gap\"\n" : "");
    const auto [code, peer] = run_against_peer(f, scene, name, cells, gas);
    ASSERT_EQ(code, 0) << name << ": " << peer.error;
    const auto summary = read_csv(f.dir / name / "summary.csv"), ledger = read_csv(f.dir / name / "ledger.csv");
    spread[conduct ? 1 : 0] = summary.at("T_std_K")[2];  // at 20 s
    const std::size_t last = ledger.at("time_s").size() - 1;
    EXPECT_LT(std::abs(ledger.at("energy_residual_J")[last]), 1e-10 * std::abs(ledger.at("heat_from_gas_J")[last]));
  }
  EXPECT_GT(spread[0], 0.5) << "the sizes heat at different rates";
  EXPECT_LT(spread[1], 0.99 * spread[0]) << "the gas gaps even the temperatures out (by 4 %: G / (h A) is 1/4)";
  std::printf("temperature spread at 20 s: %.3f K insulated, %.3f K with gas-gap conduction\n", spread[0], spread[1]);
}

TEST(CoupledRun, APeerThatDiesMidRunEndsTheRunWithinSeconds) {
  Folder f;
  const auto cells = bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {2, 2, 2});
  const std::string scene = std::string("[run]\nmode = \"coupled\"\nend_time_s = 100.0\nwindow_s = 1.0\n") + kCoupling +
                            "[particles]\ncount = 1\ndiameter_m = 2e-3\ntemperature_K = 300.0\n"
                            "positions_m = [0.01, 0.01, 0.01]\n" + kThermal;
  const auto options = f.options(scene, "dies");
  fs::create_directories(options.output_dir);
  const pid_t child = ::fork();  // before this process starts any bridge thread
  ASSERT_GE(child, 0);
  if (child == 0) {
    (void)testing::serve_uniform_gas(f.endpoint("dies"), cells, UniformGas{}, 3);
    ::_exit(0);
  }
  const auto start = std::chrono::steady_clock::now();
  bridge::ErrorCode code = bridge::ErrorCode::none;
  std::string message;
  try {
    (void)run_coupled(SceneFile::load(options.scene_file), options);
  } catch (const bridge::BridgeError& e) {
    code = e.code();
    message = e.what();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(code, bridge::ErrorCode::peer_lost) << message;
  EXPECT_NE(message.find("uniform-gas"), std::string::npos) << message;
  EXPECT_LT(seconds, 10.0);
  std::printf("the run ended %.2f s after it started: %s\n", seconds, message.c_str());
}

// The scene error of a coupled run that the fluid's cells reveal (issue 13, items 3 and 9): a fixed
// particle outside the announced block, and a block whose every cell is solid (that was exit 1).
std::string scene_error_against(const Folder& f, const std::string& name, const bridge::CartesianBlock& cells,
                                const std::string& position) {
  const std::string scene = std::string("[run]\nmode = \"coupled\"\nend_time_s = 2.0\nwindow_s = 1.0\n") + kCoupling +
                            "[particles]\ncount = 1\ndiameter_m = 2e-3\ntemperature_K = 300.0\npositions_m = " + position +
                            "\n" + kThermal;
  auto peer = std::async(std::launch::async, [&] { return testing::serve_uniform_gas(f.endpoint(name), cells, UniformGas{}); });
  const auto options = f.options(scene, name);
  std::string message = "no scene error";
  try {
    (void)run_coupled(SceneFile::load(options.scene_file), options);
  } catch (const SceneError& e) {
    message = e.what();
  }
  (void)peer.get();
  return message;
}

TEST(CoupledRun, AFixedParticleOutsideTheFluidsCellsIsASceneError) {
  Folder f;
  const auto m = scene_error_against(f, "outside", bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {2, 2, 2}),
                                     "[0.5, 0.01, 0.01]");
  EXPECT_NE(m.find("particle 1 at (0.5, 0.01, 0.01) m is outside the cells"), std::string::npos) << m;
  EXPECT_NE(m.find("x 0..0.02"), std::string::npos) << m;
}

TEST(CoupledRun, AllSolidCellsAreASceneError) {
  Folder f;
  auto cells = bridge::make_block({0, 0, 0}, {0.01, 0.01, 0.01}, {2, 2, 2});
  std::fill(cells.solid.begin(), cells.solid.end(), std::uint8_t{1});
  const auto m = scene_error_against(f, "solid", cells, "[0.01, 0.01, 0.01]");
  EXPECT_NE(m.find("all 8 cells"), std::string::npos) << m;
  EXPECT_NE(m.find("no fluid cell is left"), std::string::npos) << m;
}

}  // namespace
}  // namespace kiln::particles
