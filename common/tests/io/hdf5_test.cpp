#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "kiln/io/hdf5.hpp"

namespace {

TEST(Hdf5, WritesAndReadsDatasetsAttributesAndGrowingTables) {
  const auto path = std::filesystem::temp_directory_path() / "kiln_hdf5_test.h5";
  {
    auto file = kiln::h5::File::create(path);
    const auto g = file.root().create_group("particles");
    const std::vector<double> d{1, 2, 3, 4, 5, 6};
    g.write("diameter_m", d, {2, 3}, "m");
    g.set_attribute("count", std::int64_t{2});
    kiln::h5::GrowingTable t(g, "series", 3, "K");
    t.append(std::vector<double>{1, 2, 3});
    t.append(std::vector<double>{4, 5, 6});
  }
  auto file = kiln::h5::File::open_read(path);
  const auto g = file.root().open_group("particles");
  std::vector<std::size_t> shape;
  EXPECT_EQ(g.read_doubles("diameter_m", &shape), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(g.int_attribute("count"), 2);
  EXPECT_EQ(g.read_doubles("series", &shape), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(shape, (std::vector<std::size_t>{2, 3}));
  std::filesystem::remove(path);
}

/// Bytes the process has allocated and not freed (glibc), more exact than the resident size.
std::size_t bytes_in_use() { return mallinfo2().uordblks + mallinfo2().hblkhd; }

/// A fields.h5 snapshot of kiln-fluid: a group with a time attribute and eight small datasets with units.
void write_snapshot(kiln::h5::File& file, int n) {
  char group[16];
  std::snprintf(group, sizeof group, "t%06d", n);
  const auto g = file.root().create_group(group);
  g.set_attribute("time_s", 0.5 * n);
  const std::vector<double> values(45, 300.0);
  for (const char* name : {"T", "Y", "p", "rho", "mu", "eps", "u", "grad_p"}) g.write(name, values, {5, 3, 3}, "K");
}

TEST(Hdf5, MemoryStaysFlatOverAThousandSnapshotsOfAFileThatStaysOpen) {
  // issue 13 item 14: kiln-fluid grew for as long as it ran, with every snapshot it wrote: HDF5's
  // metadata cache kept the groups and datasets long closed (main: 28.9 kB a snapshot here; now
  // 0.9 kB, what the open root group's table of its children takes).
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer allocates outside glibc's arenas, which mallinfo2 counts";
#endif
  char file_name[64];
  std::snprintf(file_name, sizeof file_name, "kiln_hdf5_flat_%d.h5", static_cast<int>(::getpid()));
  const auto path = std::filesystem::temp_directory_path() / file_name;
  {
    auto file = kiln::h5::File::create(path);
    for (int n = 0; n < 200; ++n) write_snapshot(file, n);  // every pool and free list at its size
    file.flush();
    const std::size_t after_200 = bytes_in_use();
    for (int n = 200; n < 1000; ++n) write_snapshot(file, n);
    file.flush();
    const double per_snapshot = (static_cast<double>(bytes_in_use()) - static_cast<double>(after_200)) / 800.0;
    EXPECT_LT(per_snapshot, 2000.0) << "bytes kept per snapshot";
  }
  std::filesystem::remove(path);
}

}  // namespace
