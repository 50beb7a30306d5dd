#include "ode/block_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <stdexcept>

namespace kiln::particles {

BlockSolver::BlockSolver(void* cvode_memory, SUNContext context) : cvode_memory_(cvode_memory) {
  solver_ = SUNLinSolNewEmpty(context);
  if (!solver_) throw std::runtime_error("SUNLinSolNewEmpty failed");
  solver_->content = this;
  solver_->ops->gettype = type;
  solver_->ops->setup = setup;
  solver_->ops->solve = solve;
}

void BlockSolver::attach() {
  if (CVodeSetLinearSolver(cvode_memory_, solver_, nullptr) != CVLS_SUCCESS)
    throw std::runtime_error("CVODE: cannot attach the block linear solver");
}

// CVODE 6.4 never calls lsetup for a matrix-embedded solver, so this solver keeps CVODE's own
// heuristic itself: a new Jacobian after a Newton convergence failure or every 20 steps; a new
// gamma alone only refactors the blocks.
bool BlockSolver::jacobian_is_old() {
  long steps = 0, failures = 0;
  CVodeGetNumSteps(cvode_memory_, &steps);
  CVodeGetNumNonlinSolvConvFails(cvode_memory_, &failures);
  const bool old = stale_ || failures > failures_at_jacobian_ || steps >= steps_at_jacobian_ + 20;
  if (old) {
    steps_at_jacobian_ = steps;
    failures_at_jacobian_ = failures;
  }
  return old;
}

BlockSolver::~BlockSolver() {
  solver_->content = nullptr;
  SUNLinSolFreeEmpty(solver_);
}

SUNLinearSolver_Type BlockSolver::type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }

int BlockSolver::setup(SUNLinearSolver ls, SUNMatrix) {
  static_cast<BlockSolver*>(ls->content)->stale_ = true;
  return 0;
}

int BlockSolver::solve(SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  return static_cast<BlockSolver*>(ls->content)->solve(x, b);
}

void BlockSolver::evaluate_jacobian(const double* y) {
  const std::size_t n = batch_->particles(), s = batch_->states(), d = batch_->dynamic_states();
  jacobian_.resize(n * s * d);
  inverse_.resize(n * d * d);
  for (std::size_t i = 0; i < n; ++i) batch_->jacobian_block(i, {y + i * s, s}, {jacobian_.data() + i * s * d, s * d});
  stale_ = false;
  factored_gamma_ = -1;
  ++evaluations_;
}

void BlockSolver::factor(double gamma) {
  const std::size_t n = batch_->particles(), s = batch_->states(), d = batch_->dynamic_states();
  for (std::size_t i = 0; i < n; ++i) {
    const double* J = jacobian_.data() + i * s * d;
    double* inv = inverse_.data() + i * d * d;
    if (d == 1) {
      inv[0] = 1.0 / (1.0 - gamma * J[0]);
    } else {  // d == 2: M = I - gamma J_dd, inverse by the adjugate
      const double a = 1.0 - gamma * J[0], b = -gamma * J[1];
      const double c = -gamma * J[2], e = 1.0 - gamma * J[3];
      const double det = a * e - b * c;
      inv[0] = e / det;
      inv[1] = -b / det;
      inv[2] = -c / det;
      inv[3] = a / det;
    }
  }
  factored_gamma_ = gamma;
}

int BlockSolver::solve(N_Vector x, N_Vector b) {
  realtype t = 0, gamma = 0, rl1 = 0;
  N_Vector ypred = nullptr, y = nullptr, fn = nullptr, zn1 = nullptr;
  void* user = nullptr;
  if (CVodeGetNonlinearSystemData(cvode_memory_, &t, &ypred, &y, &fn, &gamma, &rl1, &zn1, &user) != CV_SUCCESS)
    return -1;
  if (jacobian_is_old()) evaluate_jacobian(N_VGetArrayPointer(ypred));
  if (gamma != factored_gamma_) factor(gamma);
  const std::size_t n = batch_->particles(), s = batch_->states(), d = batch_->dynamic_states();
  const double* bd = N_VGetArrayPointer(b);
  double* xd = N_VGetArrayPointer(x);
  for (std::size_t i = 0; i < n; ++i) {
    const double* J = jacobian_.data() + i * s * d;
    const double* inv = inverse_.data() + i * d * d;
    const double* bi = bd + i * s;
    double* xi = xd + i * s;
    double dyn[2];
    for (std::size_t r = 0; r < d; ++r) {
      dyn[r] = 0;
      for (std::size_t c = 0; c < d; ++c) dyn[r] += inv[r * d + c] * bi[c];
    }
    for (std::size_t r = 0; r < d; ++r) xi[r] = dyn[r];
    // Accumulator rows: x_a - gamma J_ad x_d = b_a.
    for (std::size_t r = d; r < s; ++r) {
      double sum = bi[r];
      for (std::size_t c = 0; c < d; ++c) sum += gamma * J[r * d + c] * dyn[c];
      xi[r] = sum;
    }
  }
  // Any state that is not finite (a singular block, a Jacobian that overflowed) asks CVODE to retry with
  // a smaller step (a positive value). Every entry is checked: a NaN in a later particle or state must
  // not reach the solution (the extremes matrix, tests/extremes, found one in the moisture of particle 128).
  const bool finite = std::all_of(xd, xd + n * s, [](double v) { return std::isfinite(v); });
  return finite ? 0 : 1;
}

}  // namespace kiln::particles
