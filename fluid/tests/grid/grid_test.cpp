// The Cartesian grid: cell volumes and face areas that add up to the box, the padded and compact
// index arithmetic (round trips), ghost layers, and the solid cells a scene's shapes mark.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/ghosts.hpp"
#include "kiln/testing/error_of.hpp"
#include "grid/grid.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::fluid {
namespace {

const std::array<double, 3> origin{-0.1, 0.2, 0.0}, size{0.3, 0.2, 0.05};
const std::array<int, 3> counts{6, 4, 5};

Grid box_grid(std::array<bool, 3> periodic = {false, false, false}) {
  return Grid(origin, {size[0] / counts[0], size[1] / counts[1], size[2] / counts[2]}, counts, periodic);
}

TEST(Grid, CellVolumesAndFaceAreasAddUpToTheBox) {
  const Grid g = box_grid();
  double volume = 0;
  for_each_cell(g.layout(), [&](int, int, int, std::ptrdiff_t) { volume += g.cell_volume(); });
  EXPECT_NEAR(volume, size[0] * size[1] * size[2], 1e-15);
  // the faces of one side of direction d cover the box's cross-section normal to d
  for (int d = 0; d < 3; ++d) {
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    EXPECT_NEAR(g.face_area(d) * counts[e1] * counts[e2], size[e1] * size[e2], 1e-15) << "direction " << d;
  }
  EXPECT_EQ(g.fluid_cells(), 6u * 4u * 5u);
  EXPECT_EQ(g.extent(), "x -0.1..0.2, y 0.2..0.4, z 0..0.05 m");
}

TEST(Grid, CentresLieHalfACellInAndTheClosedBoxContainsTheCorners) {
  const Grid g = box_grid();
  const auto c = g.centre(0, 3, 4);
  EXPECT_NEAR(c[0], -0.1 + 0.025, 1e-15);
  EXPECT_NEAR(c[1], 0.2 + 3.5 * 0.05, 1e-15);
  EXPECT_NEAR(c[2], 0.0 + 4.5 * 0.01, 1e-15);
  // the closed box, on a grid whose corners are exact binary numbers
  const Grid unit({0.0, -1.0, 0.5}, {0.25, 0.5, 0.125}, {4, 2, 8});
  EXPECT_TRUE(unit.contains({0.0, -1.0, 0.5}));
  EXPECT_TRUE(unit.contains({1.0, 0.0, 1.5}));
  EXPECT_FALSE(unit.contains({1.0 + 1e-9, -0.5, 1.0}));
  EXPECT_FALSE(unit.contains({0.5, -0.5, 0.5 - 1e-9}));
}

TEST(Layout, PaddedIndicesAreUniqueAndCoverTheArray) {
  const Layout l = Layout::make(counts, 2);
  std::set<std::ptrdiff_t> seen;
  for (int k = -2; k < counts[2] + 2; ++k)
    for (int j = -2; j < counts[1] + 2; ++j)
      for (int i = -2; i < counts[0] + 2; ++i) {
        const auto p = l.at(i, j, k);
        ASSERT_TRUE(seen.insert(p).second) << i << " " << j << " " << k;
        // round trip: the strides give the indices back
        const auto q = static_cast<int>(p);
        const int nx = static_cast<int>(l.stride[1]), nxy = static_cast<int>(l.stride[2]);
        EXPECT_EQ(q % nx - 2, i);
        EXPECT_EQ(q % nxy / nx - 2, j);
        EXPECT_EQ(q / nxy - 2, k);
      }
  EXPECT_EQ(seen.size(), l.size);
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), static_cast<std::ptrdiff_t>(l.size) - 1);
}

TEST(Layout, CompactIndicesRunXFastestInTheOrderOfForEachCell) {
  const Layout l = Layout::make(counts, 2);
  std::size_t expected = 0;
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
    EXPECT_EQ(l.compact(i, j, k), expected++);
    EXPECT_EQ(p, l.at(i, j, k));
    // round trip from the compact index
    const auto c = l.compact(i, j, k);
    EXPECT_EQ(static_cast<int>(c % 6), i);
    EXPECT_EQ(static_cast<int>(c / 6 % 4), j);
    EXPECT_EQ(static_cast<int>(c / 24), k);
  });
  EXPECT_EQ(expected, l.cells());
}

TEST(Layout, FacesPerDirectionAreNPlusOneOrNWhenPeriodic) {
  const Layout l = Layout::make(counts, 2);
  for (int d = 0; d < 3; ++d) {
    const int others = counts[0] * counts[1] * counts[2] / counts[d];
    for (const bool periodic : {false, true}) {
      std::size_t faces = 0;
      for_each_face(l, d, periodic, [&](std::array<int, 3>, std::size_t) {
#pragma omp atomic
        ++faces;
      });
      EXPECT_EQ(faces, static_cast<std::size_t>((counts[d] + (periodic ? 0 : 1)) * others)) << d << " " << periodic;
    }
  }
  // the active planes: k = 0 .. n[2], ghost rows in x and y included
  const auto planes = active_planes(l);
  EXPECT_EQ(planes.end - planes.begin, static_cast<std::size_t>((counts[2] + 1) * l.stride[2]));
  EXPECT_EQ(planes.begin, static_cast<std::size_t>(l.at(-2, -2, 0)));
}

TEST(Ghosts, PeriodicCopiesTheImageAndOtherSidesFollowTheirRule) {
  const Layout l = Layout::make({4, 3, 2}, 2);
  std::vector<double> a(l.size, -1.0);
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) { a[static_cast<std::size_t>(p)] = 100 * k + 10 * j + i; });
  auto periodic_x = a;
  fill_ghosts(l, {true, false, false}, periodic_x, GhostRule::zero);
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(-1, 1, 1))], 113);  // image of i = 3
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(-2, 1, 1))], 112);  // image of i = 2
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(4, 2, 0))], 20);    // image of i = 0
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(5, 2, 0))], 21);    // image of i = 1
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(1, -1, 0))], 0);    // y: zero rule
  EXPECT_EQ(periodic_x[static_cast<std::size_t>(l.at(1, 4, 1))], 0);
  auto nearest = a;
  fill_ghosts(l, {false, false, false}, nearest, GhostRule::copy_nearest);
  EXPECT_EQ(nearest[static_cast<std::size_t>(l.at(-2, 1, 1))], 110);
  EXPECT_EQ(nearest[static_cast<std::size_t>(l.at(5, 1, 1))], 113);
  EXPECT_EQ(nearest[static_cast<std::size_t>(l.at(2, -1, 0))], 2);
  EXPECT_EQ(nearest[static_cast<std::size_t>(l.at(-1, -1, 1))], 100);  // corners: x then y then z
  auto kept = a;
  fill_periodic(l, {false, false, false}, kept);
  EXPECT_EQ(kept, a);
}

Grid grid_of(const std::string& text) {
  const auto scene = SceneFile::parse("[fluid]\n" + text, "grid_test.toml");
  return read_grid(scene.table("fluid"), {false, false, false});
}

TEST(ReadGrid, SpacingFromSizeAndCells) {
  const Grid g = grid_of("[fluid.grid]\norigin_m = [1.0, 2.0, 3.0]\nsize_m = [0.4, 0.3, 0.1]\ncells = [8, 6, 1]\n");
  EXPECT_EQ(g.n(), (std::array<int, 3>{8, 6, 1}));
  EXPECT_DOUBLE_EQ(g.h()[0], 0.05);
  EXPECT_DOUBLE_EQ(g.h()[1], 0.05);
  EXPECT_DOUBLE_EQ(g.h()[2], 0.1);
  EXPECT_EQ(g.origin(), (std::array<double, 3>{1.0, 2.0, 3.0}));
}

// Solid cells are those whose centres a shape contains: a box and the outside of a cylinder (a drum),
// counted by hand from the centres.
TEST(ReadGrid, ShapesMarkTheCellsWhoseCentresTheyContain) {
  const Grid g = grid_of(R"([fluid.grid]
size_m = [1.0, 1.0, 0.1]
cells = [10, 10, 1]
[[fluid.solid]]
shape = "box"
min_m = [0.0, 0.0, -1.0]
max_m = [0.3, 0.2, 1.0]
[[fluid.solid]]
shape = "cylinder"
axis = "z"
centre_m = [0.5, 0.5, 0.0]
radius_m = 0.45
outside = true
)");
  std::size_t solid = 0;
  const auto block = g.block();
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
      const bool in_box = x <= 0.3 && y <= 0.2;
      const bool outside_drum = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) > 0.45 * 0.45;
      const bool expected = in_box || outside_drum;
      solid += expected ? 1 : 0;
      EXPECT_EQ(g.is_solid(g.layout().at(i, j, 0)), expected) << i << " " << j;
      EXPECT_EQ(block.solid[g.layout().compact(i, j, 0)] != 0, expected) << i << " " << j;
    }
  EXPECT_EQ(g.fluid_cells(), 100 - solid);
  EXPECT_EQ(block.cell_count(), 100u);
  EXPECT_EQ(block.counts, g.n());
}

std::string refusal(const std::string& text) {
  return kiln::testing::error_of([&] { (void)grid_of(text); });
}

TEST(ReadGrid, RefusesFractionalCellsAndAGridWithoutGas) {
  EXPECT_NE(refusal("[fluid.grid]\nsize_m = [1.0, 1.0, 1.0]\ncells = [2.5, 2, 2]\n").find("whole numbers"),
            std::string::npos);
  const auto none = refusal(
      "[fluid.grid]\nsize_m = [1.0, 1.0, 1.0]\ncells = [2, 2, 2]\n[[fluid.solid]]\nshape = \"box\"\n"
      "min_m = [-1.0, -1.0, -1.0]\nmax_m = [2.0, 2.0, 2.0]\n");
  EXPECT_NE(none.find("leave no gas cell"), std::string::npos) << none;
}

}  // namespace
}  // namespace kiln::fluid
