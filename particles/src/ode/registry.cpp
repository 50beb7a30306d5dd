// The only file to edit when an integrator is added.
#include "ode/cvode_integrator.hpp"
#include "ode/fixed_step.hpp"

namespace kiln::particles {

IntegrationStats& IntegrationStats::operator+=(const IntegrationStats& o) {
  steps += o.steps;
  rhs_evaluations += o.rhs_evaluations;
  jacobian_evaluations += o.jacobian_evaluations;
  error_test_failures += o.error_test_failures;
  nonlinear_failures += o.nonlinear_failures;
  root_stops += o.root_stops;
  restarts += o.restarts;
  return *this;
}

namespace {
constexpr ModelEntry<IntegratorFactory> rows[] = {
    {"cvode", "SUNDIALS CVODE 6.4, BDF orders 1-5 with Newton (Hindmarsh et al., ACM TOMS 31, 2005)",
     "rtol [-] (1e-6); max_order (5); max_steps_per_window (100000); max_step_s [s] (0: none)",
     "model = \"cvode\"\nrtol = 1e-6", make<CvodeFactory, IntegratorFactory>},
    {"explicit_euler", "forward Euler at a fixed sub-step (first order; stability checked each window)",
     "step_s [s] (required)", "model = \"explicit_euler\"\nstep_s = 0.01", make_explicit_euler},
    {"implicit_euler", "backward Euler at a fixed sub-step, simplified Newton (first order, L-stable)",
     "step_s [s] (required)", "model = \"implicit_euler\"\nstep_s = 0.1", make_implicit_euler},
};
}  // namespace

std::span<const ModelEntry<IntegratorFactory>> integrators() { return rows; }

}  // namespace kiln::particles
