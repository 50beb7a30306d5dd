#pragma once
// What the two-equation closures (k_epsilon.hpp, k_omega_sst.hpp) share: the wall cells, the
// cell-centred velocity and its gradient, the inlet turbulence and the floors of k.
#include <array>
#include <fmt/format.h>
#include <stdexcept>
#include <cstddef>
#include <vector>

#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "grid/grid.hpp"

namespace kiln::fluid::two_equation {

/// A k floor that keeps k and its ratios finite in a laminar region (inlet intensity 0).
inline constexpr double k_floor_m2_s2 = 1e-12;

/// The face of a wall (a boundary wall patch or a solid cell) next to a gas cell.
struct WallFace {
  std::size_t cell;                    // padded index of the gas cell
  int normal;                          // direction of the wall normal
  double y_m;                          // wall distance of the cell centre (h/2)
  int side;                            // -1: the wall is on the cell's min side along `normal`, +1: max
  std::array<double, 3> velocity_m_s;  // the wall's own velocity
};

/// The boundary faces of wall patches and the faces of solid cells next to gas.
std::vector<WallFace> find_walls(const Grid& grid, const Boundaries& boundaries, const FlowState& state);

/// The distance [m] of every gas cell centre to the nearest wall face centre (1e30 without walls),
/// by passing the nearest wall face from cell to neighbour cell until nothing changes (exact for the
/// plane walls of a block, within a cell size around solid shapes).
std::vector<double> wall_distance(const Grid& grid, const std::vector<WallFace>& walls);

/// k of turbulence of intensity I at speed U: 3/2 (I U)^2 (at least the floor).
double k_from_intensity(double intensity, double speed_m_s);
/// The speed of an inlet patch (the largest of its schedule, if it has one).
double inlet_speed(const BoundaryPatch& patch);
/// The largest inlet speed and initial gas speed: the scale of the initial turbulence.
double largest_speed(const Grid& grid, const Boundaries& boundaries, const FlowState& state);
/// The default inlet length scale: 0.07 x the grid's shortest side (0.07 D_h of a duct).
double default_length_scale_m(const Grid& grid);

/// uc[d] = the cell-centred gas velocity (mean of the two faces), ghosts filled.
void cell_velocity(const Grid& grid, const Boundaries& boundaries, const FlowState& state,
                   std::array<std::vector<double>, 3>& uc);
/// G[a][b] = du_a/dx_b of gas cell c: along a velocity's own direction from its two faces, across by
/// central differences of the cell-centred velocities; none across a single non-periodic layer.
void velocity_gradient(const Grid& grid, const FlowState& state, const std::array<std::vector<double>, 3>& uc,
                       std::size_t c, double (&G)[3][3]);
/// The speed of the gas in the wall cell along the wall, relative to the wall, from the cell's faces
/// (so that it needs no state of the closure: the same after a restart).
double wall_speed(const WallFace& w, const Grid& grid, const FlowState& state);

/// After a step: throws for a non-finite k or second variable (named `second`), else raises both to
/// their floors (k_floor_m2_s2, second_floor) in every gas cell.
void check_and_floor(const Grid& grid, std::vector<double>& k, std::vector<double>& second, double second_floor,
                     const char* second_name);

/// Calls f(padded index) for every gas cell.
template <class F>
void for_each_gas_cell(const Grid& grid, F&& f) {
  for_each_cell(grid.layout(), [&](int, int, int, std::ptrdiff_t p) {
    if (!grid.is_solid(p)) f(static_cast<std::size_t>(p));
  });
}

}  // namespace kiln::fluid::two_equation
