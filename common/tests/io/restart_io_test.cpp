// The pieces continued runs are built on: restart files, appending to HDF5 tables and CSV files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "kiln/io/csv_writer.hpp"
#include "kiln/io/restart_io.hpp"

namespace {

namespace fs = std::filesystem;

TEST(RestartIo, ArraysAndTheWindowComeBackAsWritten) {
  const auto path = fs::temp_directory_path() / "kiln_restart_io_test.h5";
  const kiln::restart::Arrays arrays{{"state", {1.5, -2.0, 1e-300}}, {"empty", {}}};
  kiln::restart::write_file(path, "kiln test restart 1", {17, 17.25}, [&](const kiln::h5::Group& root) {
    kiln::restart::write_arrays(root.create_group("core"), arrays);
  });
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  kiln::restart::WindowPoint at;
  const auto f = kiln::restart::open_file(path, "kiln test restart 1", at);
  EXPECT_EQ(at.window, 17);
  EXPECT_EQ(at.time_s, 17.25);
  const auto back = kiln::restart::read_arrays(f.root().open_group("core"));
  EXPECT_EQ(back, arrays);
  EXPECT_THROW((void)kiln::restart::take(back, "state", 4), std::runtime_error);  // another scene's file
  kiln::restart::WindowPoint other;
  EXPECT_THROW((void)kiln::restart::open_file(path, "kiln other restart 1", other), std::runtime_error);
  fs::remove(path);
}

TEST(RestartIo, GrowingTablesAndGroupsReopenForAppending) {
  const auto path = fs::temp_directory_path() / "kiln_restart_append_test.h5";
  {
    auto file = kiln::h5::File::create(path);
    kiln::h5::GrowingTable t(file.root(), "series", 2, "K");
    t.append(std::vector<double>{1, 2});
    (void)file.root().create_group("step_000001");
    (void)file.root().create_group("step_000000");
  }
  {
    auto file = kiln::h5::File::open_write(path);
    auto t = kiln::h5::GrowingTable::open(file.root(), "series");
    EXPECT_EQ(t.rows(), 1u);
    EXPECT_EQ(t.columns(), 2u);
    t.append(std::vector<double>{3, 4});
    EXPECT_EQ(file.root().children(), (std::vector<std::string>{"series", "step_000000", "step_000001"}));
  }
  auto file = kiln::h5::File::open_read(path);
  EXPECT_EQ(file.root().read_doubles("series"), (std::vector<double>{1, 2, 3, 4}));
  fs::remove(path);
}

TEST(RestartIo, CsvWriterAppendsWithoutASecondHeader) {
  const auto path = fs::temp_directory_path() / "kiln_csv_append_test.csv";
  {
    kiln::CsvWriter a(path, {"time_s", "x"});
    a.write_row(std::vector<double>{0, 1});
  }
  {
    kiln::CsvWriter b(path, {"time_s", "x"}, 10, true);
    b.write_row(std::vector<double>{1, 2});
  }
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  EXPECT_EQ(text.str(), "time_s,x\n0,1\n1,2\n");
  fs::remove(path);
}

}  // namespace
