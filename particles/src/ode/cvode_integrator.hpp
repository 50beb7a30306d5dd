#pragma once
// CVODE (BDF, Newton) for a particle batch: one CVODE instance per batch, kept between windows.
//
// Design, measured in bench/drying (see its README):
//  - one block-diagonal system per batch of particles, solved by a matrix-embedded linear solver that
//    inverts each particle's small block (no SUNMatrix, no dense or sparse factorisation);
//  - the error norm is the max norm of weighted components instead of the WRMS norm over the batch,
//    so every state of every particle meets the tolerance (a WRMS norm over N particles would let
//    one particle's error hide behind N - 1 accurate ones);
//  - moisture >= 0 through CVODE constraints, regime switches and dry-out through root functions.
#include "ode/batch_integrator.hpp"

namespace kiln::particles {

struct CvodeSettings {
  double relative_tolerance = 1e-6;
  int max_order = 5;
  long max_steps_per_window = 100000;
  double max_step_s = 0;  // 0: no limit
};

class CvodeFactory final : public IntegratorFactory {
 public:
  explicit CvodeFactory(const Params& p);
  explicit CvodeFactory(CvodeSettings settings) : settings_(settings) {}
  [[nodiscard]] std::unique_ptr<BatchIntegrator> make() const override;
  [[nodiscard]] double relative_tolerance() const override { return settings_.relative_tolerance; }

 private:
  CvodeSettings settings_;
};

}  // namespace kiln::particles
