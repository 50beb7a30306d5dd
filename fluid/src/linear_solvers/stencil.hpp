#pragma once
// A seven-point linear system on a padded Cartesian layout, row form
//   ap x[P] - sum_nb a_nb x[nb] = b
// with neighbour coefficients a[2 d] (the cell below in direction d) and a[2 d + 1] (above). Rows
// with ap == 0 are not unknowns: their x stays as it is. One 64-byte record per row keeps the
// sweeps on one cache line per row. Used for the momentum predictor.
#include <array>
#include <cstdint>
#include <vector>

#include "grid/layout.hpp"

namespace kiln::fluid {

struct StencilRow {
  double ap = 0.0;
  double b = 0.0;
  std::array<double, 6> a{};
};

struct Stencil7 {
  Layout layout;
  std::vector<StencilRow> rows;

  void resize(const Layout& l);
};

struct SolveReport {
  int iterations = 0;
  double residual = 0.0;  // final measure (solver-specific, see each solver)
  bool converged = false;
};

/// Red-black Gauss-Seidel sweeps until the largest change of x in a sweep is below `tolerance`
/// (absolute, in the units of x) or `max_sweeps` is reached. Periodic ghosts are refreshed between
/// colours so that rows next to a periodic side see current values.
SolveReport solve_gauss_seidel(const Stencil7& s, std::vector<double>& x, const std::array<bool, 3>& periodic,
                               double tolerance, int max_sweeps);

/// BiCGSTAB with Jacobi preconditioning on the same system; for stiff rows (large viscous
/// Courant numbers) where Gauss-Seidel stalls. Stops at ||r||_2 <= tolerance * ||b||_2.
SolveReport solve_bicgstab(const Stencil7& s, std::vector<double>& x, const std::array<bool, 3>& periodic,
                           double tolerance, int max_iterations);

}  // namespace kiln::fluid
