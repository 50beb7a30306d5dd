#pragma once
// Pressure solver: conjugate gradients preconditioned by one geometric multigrid V-cycle.
//
// The operator is the symmetric face-coefficient form of a variable-coefficient Poisson equation,
//   (A x)_P = sum_f K_f (x_P - x_nb(f)),
// with K_f >= 0 stored at the lower face of each cell (K[d][P] couples P with P - e_d). Faces to a
// Dirichlet boundary keep their K and see a ghost value 0; Neumann faces have K = 0. Coarse levels
// merge 2 cells per direction wherever the count is even and rediscretise K by summing the fine
// faces of a coarse face and dividing by the coarsening factor normal to it; restriction sums the
// residuals of the children, prolongation is piecewise constant, smoothing is red-black
// Gauss-Seidel (red then black before, black then red after, so the V-cycle is symmetric and a
// valid CG preconditioner). The coarsest level is factorised once per operator change (Eigen
// SimplicialLDLT). A system without Dirichlet faces is singular: right-hand sides are projected
// onto zero mean and the solution is returned with zero mean.
#include <array>
#include <memory>
#include <vector>

#include "grid/layout.hpp"
#include "linear_solvers/stencil.hpp"

namespace kiln::fluid {

struct MultigridSettings {
  double relative_tolerance = 1e-8;  // ||r||_2 <= tol ||b||_2 ...
  double absolute_tolerance = 0.0;   // ... or max|r| <= this (units of b)
  int max_iterations = 200;
  int pre_smooth = 2;
  int post_smooth = 2;
  int coarsest_cells = 1024;         // stop coarsening at or below this many cells
};

class PressureSolver {
 public:
  /// `layout` must have ghost >= 1; periodic directions wrap.
  PressureSolver(const Layout& layout, std::array<bool, 3> periodic, MultigridSettings settings = {});
  ~PressureSolver();
  PressureSolver(PressureSolver&&) noexcept;
  PressureSolver& operator=(PressureSolver&&) noexcept;

  /// Face coefficients of the finest level, to be filled by the caller (size layout.size each),
  /// then commit() builds the hierarchy.
  std::array<std::vector<double>, 3>& coefficients();
  void commit();
  [[nodiscard]] bool singular() const;
  [[nodiscard]] const Layout& layout() const;

  /// Solves A x = b on the finest level (x is the initial guess; both on the layout).
  SolveReport solve(const std::vector<double>& b, std::vector<double>& x);
  /// y = A x (x's periodic ghosts are refreshed first).
  void apply(std::vector<double>& x, std::vector<double>& y) const;
  [[nodiscard]] int levels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiln::fluid
