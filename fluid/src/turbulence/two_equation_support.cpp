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
        walls.push_back({static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2])), d, 0.5 * h[d], side % 2 == 0 ? -1 : 1,
                         patch.velocity_m_s});
      }
  }
  for_each_gas_cell(grid, [&](std::size_t c) {
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      if (grid.is_solid(static_cast<std::ptrdiff_t>(c - sd))) walls.push_back({c, d, 0.5 * h[d], -1, {0.0, 0.0, 0.0}});
      if (grid.is_solid(static_cast<std::ptrdiff_t>(c + sd))) walls.push_back({c, d, 0.5 * h[d], 1, {0.0, 0.0, 0.0}});
    }
  });
  return walls;
}

std::vector<double> wall_distance(const Grid& grid, const std::vector<WallFace>& walls) {
  const auto& l = grid.layout();
  struct Cell {
    std::array<int, 3> ijk;
    std::size_t p;
  };
  std::vector<Cell> cells;
  std::vector<std::array<double, 3>> centre(l.size);
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
    centre[static_cast<std::size_t>(p)] = grid.centre(i, j, k);
    if (!grid.is_solid(p)) cells.push_back({{i, j, k}, static_cast<std::size_t>(p)});
  });
  std::vector<std::array<double, 3>> points;  // the wall faces' centres
  for (const auto& w : walls) {
    auto x = centre[w.cell];
    x[static_cast<std::size_t>(w.normal)] += w.side * w.y_m;
    points.push_back(x);
  }
  const auto dist2 = [&](std::size_t p, int w) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dx = centre[p][static_cast<std::size_t>(d)] - points[static_cast<std::size_t>(w)][static_cast<std::size_t>(d)];
      s += dx * dx;
    }
    return s;
  };
  std::vector<int> nearest(l.size, -1);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const auto c = walls[w].cell;
    if (nearest[c] < 0 || dist2(c, static_cast<int>(w)) < dist2(c, nearest[c])) nearest[c] = static_cast<int>(w);
  }
  const auto relax = [&](const Cell& c) {
    bool changed = false;
    for (int d = 0; d < 3; ++d)
      for (const int step : {-1, 1}) {
        auto n = c.ijk;
        n[static_cast<std::size_t>(d)] += step;
        if (n[static_cast<std::size_t>(d)] < 0 || n[static_cast<std::size_t>(d)] >= l.n[d]) continue;
        const int w = nearest[static_cast<std::size_t>(l.at(n[0], n[1], n[2]))];
        if (w >= 0 && (nearest[c.p] < 0 || dist2(c.p, w) < dist2(c.p, nearest[c.p]))) {
          nearest[c.p] = w;
          changed = true;
        }
      }
    return changed;
  };
  for (bool changed = !walls.empty(); changed;) {
    changed = false;
    for (const auto& c : cells) changed = relax(c) || changed;
    for (auto it = cells.rbegin(); it != cells.rend(); ++it) changed = relax(*it) || changed;
  }
  std::vector<double> y(l.size, 1e30);
  for (const auto& c : cells)
    if (nearest[c.p] >= 0) y[c.p] = std::sqrt(dist2(c.p, nearest[c.p]));
  return y;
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

void check_and_floor(const Grid& grid, std::vector<double>& k, std::vector<double>& second, double second_floor,
                     const char* second_name) {
  for_each_gas_cell(grid, [&](std::size_t c) {
    if (!std::isfinite(k[c]) || !std::isfinite(second[c]))
      throw std::runtime_error(fmt::format("turbulence: non-finite k = {} or {} = {} at padded cell {}", k[c], second_name,
                                           second[c], c));
    k[c] = std::max(k[c], k_floor_m2_s2);
    second[c] = std::max(second[c], second_floor);
  });
}

double wall_speed(const WallFace& w, const Grid& grid, const FlowState& state) {
  double s2 = 0.0;
  for (int a = 0; a < 3; ++a)
    if (a != w.normal) {
      const auto ua = static_cast<std::size_t>(a);
      const auto sa = static_cast<std::size_t>(grid.layout().stride[a]);
      const double du = 0.5 * (state.u[ua][w.cell] + state.u[ua][w.cell + sa]) - w.velocity_m_s[ua];
      s2 += du * du;
    }
  return std::sqrt(s2);
}

}  // namespace kiln::fluid::two_equation
