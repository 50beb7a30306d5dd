#include <gtest/gtest.h>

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

}  // namespace
