#include "equations/face_kinds.hpp"

#include "grid/ghosts.hpp"

namespace kiln::fluid {

void classify_faces(const Grid& grid, const Boundaries& bc, FlowState& s) {
  const auto& l = grid.layout();
  for (int d = 0; d < 3; ++d) {
    auto& kind = s.face[d];
    std::fill(kind.begin(), kind.end(), FaceKind::blocked);
    const auto sd = l.stride[d];
    std::array<int, 3> hi = l.n;
    hi[d] += 1;
    for (int k = 0; k < hi[2]; ++k)
      for (int j = 0; j < hi[1]; ++j)
        for (int i = 0; i < hi[0]; ++i) {
          const std::array<int, 3> c{i, j, k};
          const auto f = l.at(i, j, k);
          const auto fu = static_cast<std::size_t>(f);
          const bool lo_side = c[d] == 0;
          const bool hi_side = c[d] == l.n[d];
          if (grid.periodic(d)) {
            if (hi_side) continue;  // image of face 0, filled below
            const bool solid = grid.is_solid(f) || grid.is_solid(f - sd);
            kind[fu] = solid ? FaceKind::blocked : FaceKind::unknown;
            continue;
          }
          if (!lo_side && !hi_side) {
            kind[fu] = (grid.is_solid(f) || grid.is_solid(f - sd)) ? FaceKind::blocked : FaceKind::unknown;
            continue;
          }
          const int side = 2 * d + (hi_side ? 1 : 0);
          const auto cell = boundary_cell(side, c, grid);
          if (grid.is_solid(l.at(cell[0], cell[1], cell[2]))) continue;
          const auto& patch = bc.at(side, cell[0], cell[1], cell[2]);
          switch (patch.type) {
            case BoundaryType::inlet:
              kind[fu] = FaceKind::fixed;
              s.u[d][fu] = patch.velocity_m_s[d];
              break;
            case BoundaryType::outlet: kind[fu] = FaceKind::outlet; break;
            default:
              kind[fu] = FaceKind::fixed;
              s.u[d][fu] = 0.0;
              break;
          }
        }
    fill_periodic(l, {grid.periodic(0), grid.periodic(1), grid.periodic(2)}, kind);
  }
}

}  // namespace kiln::fluid
