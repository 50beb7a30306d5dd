#pragma once
// Integrators of a particle batch over one coupling window, selected by [integrator] model = ...
// (ode/registry.cpp): "cvode" (BDF, Newton, error-controlled), and the cheap fixed-step
// "explicit_euler" and "implicit_euler" that trade accuracy for speed.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "kiln/registry/model_registry.hpp"
#include "ode/ode_batch.hpp"

namespace kiln::particles {

struct IntegrationStats {
  std::int64_t steps = 0;
  std::int64_t rhs_evaluations = 0;
  std::int64_t jacobian_evaluations = 0;
  std::int64_t error_test_failures = 0;
  std::int64_t nonlinear_failures = 0;
  std::int64_t root_stops = 0;
  std::int64_t restarts = 0;
  IntegrationStats& operator+=(const IntegrationStats& o);
};

/// Integrates one batch; keeps whatever history it needs between windows.
class BatchIntegrator {
 public:
  virtual ~BatchIntegrator() = default;
  /// Advances y (layout of OdeBatch) from t0 to t1.
  virtual void integrate(OdeBatch& batch, double t0, double t1, std::span<double> y) = 0;
  /// Forgets history (the batch's particles changed).
  virtual void reset() = 0;
  [[nodiscard]] virtual IntegrationStats stats() const = 0;
};

/// Built from [integrator]; makes one BatchIntegrator per particle batch.
class IntegratorFactory {
 public:
  virtual ~IntegratorFactory() = default;
  [[nodiscard]] virtual std::unique_ptr<BatchIntegrator> make() const = 0;
  /// Relative tolerance the dynamic states' absolute tolerances are scaled with.
  [[nodiscard]] virtual double relative_tolerance() const = 0;
};

std::span<const ModelEntry<IntegratorFactory>> integrators();

}  // namespace kiln::particles
