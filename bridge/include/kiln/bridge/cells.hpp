#pragma once
// The fluid's cells, announced once at the handshake (PROTOCOL.md section 6). The particle side
// maps particles to these cells; every cell field is one value (or one vector) per cell in this order.
#include <array>
#include <cstdint>
#include <variant>
#include <vector>

namespace kiln::bridge {

/// A Cartesian block of counts[0] x counts[1] x counts[2] cells, x fastest: cell (i,j,k) has index
/// i + counts[0] * (j + counts[1] * k) and centre origin + (i + 1/2, j + 1/2, k + 1/2) * spacing.
struct CartesianBlock {
  std::array<double, 3> origin{};         // m, lower corner
  std::array<double, 3> spacing{};        // m, > 0
  std::array<std::uint64_t, 3> counts{};  // >= 1 each
  std::vector<std::uint8_t> solid{};      // one byte per cell: 1 = solid (no gas), 0 = fluid
  friend bool operator==(const CartesianBlock&, const CartesianBlock&) = default;
};

/// Any other mesh: one centroid (x,y,z interleaved, m) and one volume (m3) per cell.
struct CellCloud {
  std::vector<double> centroids{};  // 3 n
  std::vector<double> volumes{};    // n, > 0
  friend bool operator==(const CellCloud&, const CellCloud&) = default;
};

using CellLayout = std::variant<CartesianBlock, CellCloud>;

[[nodiscard]] std::uint64_t cell_count(const CellLayout& cells) noexcept;

/// A block with no solid cells.
[[nodiscard]] CartesianBlock make_block(std::array<double, 3> origin, std::array<double, 3> spacing,
                                        std::array<std::uint64_t, 3> counts);

}  // namespace kiln::bridge
