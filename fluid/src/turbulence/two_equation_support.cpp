#include "turbulence/two_equation_support.hpp"

#include <algorithm>
#include <cmath>

#include "equations/face_kinds.hpp"
#include "grid/ghosts.hpp"

namespace kiln::fluid::two_equation {

namespace {
double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

std::vector<WallFace> find_walls(const Grid& grid, const Boundaries& bc, const FlowState& state) {
  const auto& l = grid.layout();
  const auto& h = grid.h();
  std::vector<WallFace> walls;
  for (int side = 0; side < 6; ++side) {
    const int d = side / 2;
    if (grid.periodic(d)) continue;
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    std::array<int, 3> c{};
    c[d] = side % 2 == 0 ? 0 : l.n[d];
    for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
      for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1]) {
        const auto f = static_cast<std::size_t>(l.at(c[0], c[1], c[2]));
        if (state.face[static_cast<std::size_t>(d)][f] == FaceKind::blocked) continue;
        const auto cell = boundary_cell(side, c, grid);
        const auto& patch = bc.at(side, cell[0], cell[1], cell[2]);
        if (patch.type != BoundaryType::wall) continue;
        walls.push_back({static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2])), d, 0.5 * h[d], patch.velocity_m_s});
      }
  }
  for_each_gas_cell(grid, [&](std::size_t c) {
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      for (const std::size_t nb : {c - sd, c + sd})
        if (grid.is_solid(static_cast<std::ptrdiff_t>(nb))) walls.push_back({c, d, 0.5 * h[d], {0.0, 0.0, 0.0}});
    }
  });
  return walls;
}

double k_from_intensity(double intensity, double speed_m_s) {
  return std::max(1.5 * intensity * intensity * speed_m_s * speed_m_s, k_floor_m2_s2);
}

double inlet_speed(const BoundaryPatch& patch) {
  double speed = norm(patch.velocity_m_s);
  for (const double v : patch.schedule_normal_velocity_m_s) speed = std::max(speed, std::abs(v));
  return speed;
}

double largest_speed(const Grid& grid, const Boundaries& boundaries, const FlowState& state) {
  double speed = 0.0;
  for (const auto& patch : boundaries.patches())
    if (patch.type == BoundaryType::inlet) speed = std::max(speed, inlet_speed(patch));
  for_each_gas_cell(grid, [&](std::size_t c) { speed = std::max(speed, norm({state.u[0][c], state.u[1][c], state.u[2][c]})); });
  return speed;
}

double default_length_scale_m(const Grid& grid) {
  const auto& l = grid.layout();
  return 0.07 * std::min({l.n[0] * grid.h()[0], l.n[1] * grid.h()[1], l.n[2] * grid.h()[2]});
}

void cell_velocity(const Grid& grid, const Boundaries& boundaries, const FlowState& state,
                   std::array<std::vector<double>, 3>& uc) {
  const auto& l = grid.layout();
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    auto& out = uc[static_cast<std::size_t>(d)];
    const auto& u = state.u[static_cast<std::size_t>(d)];
    for_each_gas_cell(grid, [&](std::size_t c) { out[c] = 0.5 * (u[c] + u[c + sd]); });
    fill_ghosts(l, boundaries.periodic_directions(), out, GhostRule::copy_nearest);
  }
}

void velocity_gradient(const Grid& grid, const FlowState& state, const std::array<std::vector<double>, 3>& uc,
                       std::size_t c, double (&G)[3][3]) {
  const auto& l = grid.layout();
  const auto& h = grid.h();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const auto sb = static_cast<std::size_t>(l.stride[b]);
      const auto ua = static_cast<std::size_t>(a);
      if (a == b) G[a][b] = (state.u[ua][c + sb] - state.u[ua][c]) / h[b];
      else if (l.n[b] == 1 && !grid.periodic(b)) G[a][b] = 0.0;
      else G[a][b] = (uc[ua][c + sb] - uc[ua][c - sb]) / (2.0 * h[b]);
    }
}

double wall_speed(const WallFace& w, const std::array<std::vector<double>, 3>& uc) {
  double s2 = 0.0;
  for (int a = 0; a < 3; ++a)
    if (a != w.normal) {
      const double du = uc[static_cast<std::size_t>(a)][w.cell] - w.velocity_m_s[static_cast<std::size_t>(a)];
      s2 += du * du;
    }
  return std::sqrt(s2);
}

}  // namespace kiln::fluid::two_equation
