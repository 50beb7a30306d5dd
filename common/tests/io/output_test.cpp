// Checked output (kiln/io): a write that does not fit fails with OutputError and leaves what was
// there before; a run folder is held by one process of each role.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/file.h>
#include <unistd.h>
#include <vector>

#include "kiln/io/csv_writer.hpp"
#include "kiln/io/hdf5.hpp"
#include "kiln/io/output_error.hpp"
#include "kiln/io/run_folder.hpp"
#include "kiln/io/text_file.hpp"

namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kiln_output_test_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The size limit of the test switch for the scope of one test.
struct FileSizeLimit {
  explicit FileSizeLimit(std::size_t bytes) { ::setenv("KILN_TEST_FILE_SIZE_LIMIT", std::to_string(bytes).c_str(), 1); }
  ~FileSizeLimit() { ::unsetenv("KILN_TEST_FILE_SIZE_LIMIT"); }
};

TEST(CheckedOutput, CsvRowThatDoesNotFitFailsAndLeavesWholeRows) {
  const auto dir = fresh_dir("csv");
  const auto path = dir / "table.csv";
  kiln::CsvWriter csv(path, {"time_s", "value"});
  csv.write_row(std::vector<double>{1, 2});
  const std::string before = read(path);
  FileSizeLimit limit(before.size() + 3);  // the next row does not fit
  try {
    csv.write_row(std::vector<double>{3, 4});
    FAIL() << "a row past the limit was written";
  } catch (const kiln::OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "disk full at " + path.string());
  }
  EXPECT_EQ(read(path), before);
  std::filesystem::remove_all(dir);
}

TEST(CheckedOutput, ReplacedFileKeepsItsOldContentWhenTheNewOneDoesNotFit) {
  const auto dir = fresh_dir("replace");
  const auto path = dir / "index.xmf";
  kiln::replace_text_file(path, "old");
  FileSizeLimit limit(5);
  EXPECT_THROW(kiln::replace_text_file(path, "a longer new text"), kiln::OutputError);
  EXPECT_EQ(read(path), "old");
  EXPECT_FALSE(std::filesystem::exists(dir / "index.xmf.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(CheckedOutput, Hdf5OutputWithoutRoomIsRefusedBeforeAnythingIsWritten) {
  const auto dir = fresh_dir("h5");
  const auto path = dir / "fields.h5";
  {
    auto f = kiln::h5::File::create(path);
    const std::vector<double> a(1000, 1.0);
    f.reserve(a.size() * sizeof(double));
    f.root().create_group("step_000000").write("T", a, {a.size()}, "K");
    f.flush();
    const auto written = std::filesystem::file_size(path);
    FileSizeLimit limit(written + 1000);  // less than the next output with HDF5's margin
    try {
      f.reserve(a.size() * sizeof(double));
      FAIL() << "reserve() did not refuse";
    } catch (const kiln::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("disk full at " + path.string()), std::string::npos) << e.what();
    }
  }
  auto f = kiln::h5::File::open_read(path);
  EXPECT_EQ(f.root().open_group("step_000000").read_doubles("T").size(), 1000U);
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, SecondHolderOfARoleIsRefusedWithThePidOtherRolesAndLaterRunsAreNot) {
  const auto dir = fresh_dir("lock");
  {
    const kiln::RunFolder first(dir, "fluid", "kiln-fluid");
    try {
      const kiln::RunFolder second(dir, "fluid", "kiln-fluid");
      FAIL() << "a second holder of the fluid role was let in";
    } catch (const kiln::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("kiln-fluid (pid " + std::to_string(::getpid()) + ")"), std::string::npos)
          << e.what();
    }
    const kiln::RunFolder other_role(dir, "particles", "kiln-particles");
    EXPECT_FALSE(other_role.shared_with_runner());
  }
  const kiln::RunFolder later(dir, "fluid", "kiln-fluid");
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, ProcessSharesTheLockItsRunnerPassedOn) {
  const auto dir = fresh_dir("inherit");
  const int fd = ::open(kiln::RunFolder::lock_file(dir, "particles").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // the runner's lock
  ::setenv("KILN_RUN_LOCK_FDS", std::to_string(fd).c_str(), 1);
  {
    const kiln::RunFolder child(dir, "particles", "kiln-particles");
    EXPECT_TRUE(child.shared_with_runner());
  }
  ::unsetenv("KILN_RUN_LOCK_FDS");
  EXPECT_THROW(kiln::RunFolder(dir, "particles", "kiln-particles"), kiln::OutputError);  // without the token
  ::close(fd);
  std::filesystem::remove_all(dir);
}

}  // namespace
