#pragma once
// The cheap integrators: fixed sub-steps of length <= step_s inside each window.
//  explicit_euler: y += h f(y). First order; stable only while h |lambda| < 2, which is checked at
//                  the start of every window (clear error instead of a blow-up).
//  implicit_euler: y_new = y + h f(y_new) by Newton with per-particle block Jacobians. First order,
//                  unconditionally stable.
// Both finish each sub-step with y_new = y + h f(y*) so that every linear invariant (the energy and
// water ledgers) holds to round-off, whatever the step.
#include "ode/batch_integrator.hpp"

namespace kiln::particles {

struct FixedStepSettings {
  double step_s = 1e-3;
  bool implicit = false;
};

class FixedStepFactory final : public IntegratorFactory {
 public:
  FixedStepFactory(const Params& p, bool implicit);
  explicit FixedStepFactory(FixedStepSettings s) : settings_(s) {}
  [[nodiscard]] std::unique_ptr<BatchIntegrator> make() const override;
  [[nodiscard]] double relative_tolerance() const override { return 1e-6; }

 private:
  FixedStepSettings settings_;
};

std::unique_ptr<IntegratorFactory> make_explicit_euler(const Params& p);
std::unique_ptr<IntegratorFactory> make_implicit_euler(const Params& p);

}  // namespace kiln::particles
