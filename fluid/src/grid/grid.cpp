#include "grid/grid.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "grid/ghosts.hpp"
#include "grid/shapes.hpp"
#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::fluid {

Grid::Grid(std::array<double, 3> origin_m, std::array<double, 3> spacing_m, std::array<int, 3> counts,
           std::array<bool, 3> periodic)
    : layout_(Layout::make(counts, 2)), origin_(origin_m), spacing_(spacing_m), periodic_(periodic),
      solid_(layout_.size, 0) {}

void Grid::set_solid(int i, int j, int k, bool s) { solid_[static_cast<std::size_t>(layout_.at(i, j, k))] = s ? 1 : 0; }

void Grid::finish_solids() {
  // Ghost cells beyond a non-periodic side are not solid (the boundary condition decides there).
  fill_ghosts(layout_, periodic_, solid_, GhostRule::zero);
}

bool Grid::contains(const std::array<double, 3>& x) const {
  for (int d = 0; d < 3; ++d)
    if (!(x[d] >= origin_[d] && x[d] <= origin_[d] + layout_.n[d] * spacing_[d])) return false;
  return true;
}

std::string Grid::extent() const {
  std::string span;
  for (int d = 0; d < 3; ++d)
    span += fmt::format("{}{} {:g}..{:g}", d == 0 ? "" : ", ", "xyz"[d], origin_[d], origin_[d] + layout_.n[d] * spacing_[d]);
  return span + " m";
}

CartesianBlock Grid::block() const {
  CartesianBlock b{origin_, spacing_, layout_.n, std::vector<std::uint8_t>(layout_.cells())};
  for_each_cell(layout_, [&](int i, int j, int k, std::ptrdiff_t p) {
    b.solid[layout_.compact(i, j, k)] = solid_[static_cast<std::size_t>(p)];
  });
  return b;
}

std::size_t Grid::fluid_cells() const {
  std::size_t count = 0;
  for_each_cell(layout_, [&](int, int, int, std::ptrdiff_t p) { count += solid_[static_cast<std::size_t>(p)] ? 0 : 1; });
  return count;
}

namespace {

// kiln-fluid holds about 660 bytes per cell (fields, face arrays, multigrid levels, sources; measured:
// a 100 x 100 x 100 grid checks with 662 MB of resident memory, 50 x 50 x 50 with 103 MB).
constexpr double bytes_per_cell = 700.0;

double physical_memory_bytes() {
  return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
}

// A grid the machine cannot hold is refused here, not by std::bad_alloc (or the kernel) later.
void require_memory_for(const Params& g, double cells) {
  const double needed = cells * bytes_per_cell, memory = physical_memory_bytes();
  if (memory > 0 && needed > memory)
    g.fail("cells", fmt::format("{:.3g} cells need about {:.3g} GB ({:g} bytes each), more than this machine's {:.3g} GB of "
                                "memory; use fewer cells",
                                cells, 1e-9 * needed, bytes_per_cell, 1e-9 * memory));
}

}  // namespace

Grid read_grid(const Params& fluid, std::array<bool, 3> periodic) {
  const auto g = fluid.table("grid");
  const auto origin = read_point_or(g, "origin_m", {0.0, 0.0, 0.0});
  const auto size = g.numbers("size_m", quantity::length_m, 3);
  const auto cells = g.numbers("cells", Range::closed(1, 1 << 14), 3);
  std::array<int, 3> n{};
  std::array<double, 3> h{};
  std::array<double, 3> o{};
  for (int d = 0; d < 3; ++d) {
    n[d] = static_cast<int>(cells[d]);
    if (static_cast<double>(n[d]) != cells[d]) g.fail("cells", "cells must be whole numbers");
    h[d] = size[d] / n[d];
    o[d] = origin[d];
  }
  const double count = static_cast<double>(n[0]) * n[1] * n[2];
  if (count > 2.0e8) g.fail("cells", "more than 2e8 cells do not fit this solver");
  require_memory_for(g, count);
  Grid grid(o, h, n, periodic);
  for (const auto& t : fluid.tables("solid")) {
    const Shape s = read_shape(t);
    for_each_cell(grid.layout(), [&](int i, int j, int k, std::ptrdiff_t) {
      if (s.contains(grid.centre(i, j, k))) grid.set_solid(i, j, k, true);
    });
  }
  grid.finish_solids();
  if (grid.fluid_cells() == 0) fluid.fail("solid", "the [[fluid.solid]] shapes leave no gas cell");
  return grid;
}

}  // namespace kiln::fluid
