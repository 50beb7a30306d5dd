// The standalone run: shipped example scenes validate, a short run writes readable results, and
// porosity/sources can come from an HDF5 file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include "kiln/io/hdf5.hpp"
#include "output/run.hpp"
#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

std::filesystem::path source_dir() {
  const char* s = std::getenv("KILN_SOURCE_DIR");
  return std::filesystem::path(s ? s : ".") / "fluid/tests/scenes";
}

TEST(StandaloneRun, ExampleScenesValidate) {
  for (const char* name : {"cavity_re100.toml", "silo_slot.toml"}) {
    RunOptions o{source_dir() / name, std::filesystem::temp_directory_path() / "kiln_fluid_check", true, {}};
    EXPECT_EQ(run_prescribed(SceneFile::load(o.scene_file), o), 0) << name;
  }
}

TEST(StandaloneRun, ShortRunWritesFieldsXdmfProbesAndBalance) {
  const auto out = std::filesystem::temp_directory_path() / "kiln_fluid_run_test";
  std::filesystem::remove_all(out);
  // the silo slot, shortened
  std::string text = testing::read_text(source_dir() / "silo_slot.toml");
  text.replace(text.find("end_time_s = 2.0"), 16, "end_time_s = 0.02");
  text.replace(text.find("interval_s = 0.5"), 16, "interval_s = 0.01");
  RunOptions o{"silo_slot.toml", out, false, {}};
  ASSERT_EQ(run_prescribed(SceneFile::parse(text, "silo_slot.toml"), o), 0);
  auto f = h5::File::open_read(out / "fields.h5");
  std::vector<std::size_t> shape;
  const auto T = f.root().open_group("step_000002").read_doubles("gas_temperature", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{1, 48, 24}));
  for (const double t : T) EXPECT_TRUE(t >= 300.0 - 1e-9 && t <= 413.0 + 1e-9);
  const auto u = f.root().open_group("step_000002").read_doubles("gas_velocity", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{1, 48, 24, 3}));
  const std::string xmf = testing::read_text(out / "fields.xmf");
  EXPECT_NE(xmf.find("fields.h5:/step_000002/gas_temperature"), std::string::npos);
  EXPECT_NE(xmf.find("3DCoRectMesh"), std::string::npos);
  std::ifstream b(out / "balance.csv");
  std::string header;
  std::getline(b, header);
  EXPECT_EQ(header.substr(0, 14), "time_s,dt_s,co");
  EXPECT_TRUE(std::filesystem::exists(out / "probes.csv"));
}

TEST(StandaloneRun, LinearSolvesStoppedAtTheirCapAreWarnedOnceAndCounted) {
  // issue 13 item 14: the momentum solver hit its 200-iteration cap with nothing in the log. With a
  // cap of 2 every step is capped: one warning at the first, one count at the end, nothing between.
  const auto out = std::filesystem::temp_directory_path() / "kiln_fluid_capped";
  std::filesystem::remove_all(out);
  std::string text = testing::read_text(source_dir() / "silo_slot.toml");
  text.replace(text.find("end_time_s = 2.0"), 16, "end_time_s = 0.02");
  text += "\n[fluid.numerics]\nmomentum_max_iterations = 2\n";
  auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(1000);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  RunOptions o{"silo_slot.toml", out, false, {}};
  const int status = run_prescribed(SceneFile::parse(text, "silo_slot.toml"), o);
  spdlog::set_default_logger(previous);
  ASSERT_EQ(status, 0);
  int first = 0, summary = 0;
  std::string lines;
  for (const auto& l : sink->last_formatted()) {
    lines += l;
    first += l.find("the momentum solver stopped at its cap of 2 iterations") != std::string::npos;
    summary += l.find("linear solves that stopped at their iteration cap: momentum in") != std::string::npos;
  }
  EXPECT_EQ(first, 1) << lines;
  EXPECT_EQ(summary, 1) << lines;
}

TEST(StandaloneRun, PorosityAndSourcesFromAnHdf5File) {
  const auto dir = std::filesystem::temp_directory_path() / "kiln_fluid_h5_sources";
  std::filesystem::create_directories(dir);
  {
    auto f = h5::File::create(dir / "sources.h5");
    std::vector<double> solid(8 * 8, 0.0), heat(8 * 8, 0.0);
    for (std::size_t c = 0; c < 32; ++c) solid[c] = 0.5;  // lower half of an 8 x 8 box
    heat[63] = 1000.0;
    f.root().write("solid_volume_fraction", solid, {64});
    f.root().write("heat_source", heat, {64});
  }
  std::string text = testing::cavity_scene(8, 100, 1.0);
  text += "\n[fluid.prescribed]\nfile = \"" + (dir / "sources.h5").string() + "\"\n";
  text.replace(text.find("energy = false"), 14, "energy = true");
  FluidSolver s(SceneFile::parse(text));
  const auto& st = s.state();
  const auto& l = s.grid().layout();
  EXPECT_DOUBLE_EQ(st.eps[static_cast<std::size_t>(l.at(0, 0, 0))], 0.5);
  EXPECT_DOUBLE_EQ(st.eps[static_cast<std::size_t>(l.at(7, 7, 0))], 1.0);
  EXPECT_DOUBLE_EQ(st.heat_source[static_cast<std::size_t>(l.at(7, 7, 0))], 1000.0);
  // a dataset of the wrong size is a scene error naming the file and dataset
  {
    auto f = h5::File::create(dir / "bad.h5");
    std::vector<double> v(10, 0.0);
    f.root().write("heat_source", v, {10});
  }
  std::string bad = testing::cavity_scene(8, 100, 1.0) + "\n[fluid.prescribed]\nfile = \"" + (dir / "bad.h5").string() + "\"\n";
  try {
    FluidSolver t(SceneFile::parse(bad, "bad.toml"));
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("heat_source"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kiln::fluid
