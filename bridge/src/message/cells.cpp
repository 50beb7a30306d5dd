#include "kiln/bridge/cells.hpp"

namespace kiln::bridge {

std::uint64_t cell_count(const CellLayout& cells) noexcept {
  if (const auto* b = std::get_if<CartesianBlock>(&cells)) return b->counts[0] * b->counts[1] * b->counts[2];
  return std::get<CellCloud>(cells).volumes.size();
}

CartesianBlock make_block(std::array<double, 3> origin, std::array<double, 3> spacing,
                          std::array<std::uint64_t, 3> counts) {
  CartesianBlock b{origin, spacing, counts, {}};
  b.solid.assign(counts[0] * counts[1] * counts[2], 0);
  return b;
}

}  // namespace kiln::bridge
