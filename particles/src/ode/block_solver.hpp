#pragma once
// Matrix-embedded linear solver for CVODE's Newton systems (I - gamma J) x = b of a particle batch.
// J is block diagonal: per particle a states x dynamic block (accumulator columns are zero), so the
// solve inverts a 1x1 or 2x2 block per particle and back-substitutes the accumulator rows.
// The Jacobian blocks are recomputed when CVODE asks for a linear-solver setup; a change of gamma
// alone only refactors the blocks.
#include <span>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <vector>

#include "ode/ode_batch.hpp"

namespace kiln::particles {

class BlockSolver {
 public:
  BlockSolver(void* cvode_memory, SUNContext context);
  ~BlockSolver();
  BlockSolver(const BlockSolver&) = delete;
  BlockSolver& operator=(const BlockSolver&) = delete;

  /// Attaches the solver to the CVODE memory given at construction.
  void attach();
  void set_batch(OdeBatch& batch) noexcept { batch_ = &batch; }
  /// Forces a new Jacobian at the next solve (after a restart).
  void invalidate() noexcept {
    stale_ = true;
    steps_at_jacobian_ = failures_at_jacobian_ = 0;
  }
  /// Jacobian evaluations (one block per particle each) since construction.
  [[nodiscard]] long jacobian_evaluations() const noexcept { return evaluations_; }

 private:
  static SUNLinearSolver_Type type(SUNLinearSolver);
  static int setup(SUNLinearSolver ls, SUNMatrix);
  static int solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, realtype tol);
  int solve(N_Vector x, N_Vector b);
  bool jacobian_is_old();
  void evaluate_jacobian(const double* y);
  void factor(double gamma);

  void* cvode_memory_;
  SUNLinearSolver solver_;
  OdeBatch* batch_ = nullptr;
  bool stale_ = true;
  double factored_gamma_ = -1;
  long evaluations_ = 0;
  long steps_at_jacobian_ = 0, failures_at_jacobian_ = 0;
  std::vector<double> jacobian_;  // per particle: states x dynamic, row-major
  std::vector<double> inverse_;   // per particle: dynamic x dynamic inverse of (I - gamma J_dd)
};

}  // namespace kiln::particles
