#pragma once
// Classifies every face of the staggered grid from the solid cells and the boundary patches, and
// writes the prescribed velocities of fixed faces (inlets; walls and symmetry planes get 0).
#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "grid/grid.hpp"

namespace kiln::fluid {

void classify_faces(const Grid& grid, const Boundaries& boundaries, FlowState& state);

/// Cell next to boundary face (i, j, k) of direction d on the min (side even) or max side.
inline std::array<int, 3> boundary_cell(int side, std::array<int, 3> face, const Grid& grid) {
  const int d = side / 2;
  if (side % 2 == 1) face[d] = grid.n()[d] - 1;
  return face;
}

}  // namespace kiln::fluid
