#pragma once
// The fluid's Cartesian block: geometry, padded layout, solid cells and periodic directions.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grid/layout.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::fluid {

/// What the fluid announces to the coupling once: a Cartesian block of cells, x fastest.
/// Cell (i, j, k) has centre origin + (i + 1/2, j + 1/2, k + 1/2) * spacing and compact index
/// i + counts[0] * (j + counts[1] * k); solid[c] = 1 marks cells that hold no gas.
struct CartesianBlock {
  std::array<double, 3> origin_m{};
  std::array<double, 3> spacing_m{};
  std::array<int, 3> counts{};
  std::vector<std::uint8_t> solid;
  [[nodiscard]] std::size_t cell_count() const { return solid.size(); }
};

class Grid {
 public:
  Grid() = default;
  /// `periodic[d]`: direction d wraps around (both of its sides must say so in the scene).
  Grid(std::array<double, 3> origin_m, std::array<double, 3> spacing_m, std::array<int, 3> counts,
       std::array<bool, 3> periodic = {false, false, false});

  [[nodiscard]] const Layout& layout() const { return layout_; }
  [[nodiscard]] const std::array<int, 3>& n() const { return layout_.n; }
  [[nodiscard]] const std::array<double, 3>& h() const { return spacing_; }
  [[nodiscard]] const std::array<double, 3>& origin() const { return origin_; }
  [[nodiscard]] bool periodic(int d) const { return periodic_[d]; }
  [[nodiscard]] double cell_volume() const { return spacing_[0] * spacing_[1] * spacing_[2]; }
  /// Area of a face normal to direction d.
  [[nodiscard]] double face_area(int d) const { return cell_volume() / spacing_[d]; }
  [[nodiscard]] std::array<double, 3> centre(int i, int j, int k) const {
    return {origin_[0] + (i + 0.5) * spacing_[0], origin_[1] + (j + 0.5) * spacing_[1],
            origin_[2] + (k + 0.5) * spacing_[2]};
  }

  /// True when x lies in the block (its closed box).
  [[nodiscard]] bool contains(const std::array<double, 3>& x) const;
  /// "x 0..0.15, y 0..0.09, z 0..0.09 m", for messages about places outside the grid.
  [[nodiscard]] std::string extent() const;

  /// Solid flags on the padded layout; ghost cells copy their periodic image or are fluid.
  [[nodiscard]] const std::vector<std::uint8_t>& solid() const { return solid_; }
  [[nodiscard]] bool is_solid(std::ptrdiff_t p) const { return solid_[static_cast<std::size_t>(p)] != 0; }
  void set_solid(int i, int j, int k, bool s);
  /// Refreshes the ghost layers of the solid flags after set_solid calls.
  void finish_solids();
  [[nodiscard]] CartesianBlock block() const;
  [[nodiscard]] std::size_t fluid_cells() const;

 private:
  Layout layout_;
  std::array<double, 3> origin_{};
  std::array<double, 3> spacing_{1.0, 1.0, 1.0};
  std::array<bool, 3> periodic_{};
  std::vector<std::uint8_t> solid_;
};

/// [fluid.grid] origin_m, size_m, cells and [[fluid.solid]] shapes.
Grid read_grid(const Params& fluid, std::array<bool, 3> periodic);

}  // namespace kiln::fluid
