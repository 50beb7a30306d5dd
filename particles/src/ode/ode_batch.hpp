#pragma once
// The ODE system of a batch of independent particles, as the integrators see it.
//
// Each particle owns a block of `states()` consecutive entries: first its `dynamic_states()` (the
// ones the right-hand side depends on), then accumulators (time integrals of fluxes that feed no
// derivative). The Jacobian is therefore block diagonal with blocks of states() x dynamic_states()
// and identity columns for the accumulators; integrators exploit that structure.
#include <cstddef>
#include <span>

namespace kiln::particles {

class OdeBatch {
 public:
  virtual ~OdeBatch() = default;
  [[nodiscard]] virtual std::size_t particles() const = 0;
  [[nodiscard]] virtual std::size_t states() const = 0;          // per particle
  [[nodiscard]] virtual std::size_t dynamic_states() const = 0;  // per particle, first in the block

  /// dy/dt for every particle.
  virtual void derivatives(std::span<const double> y, std::span<double> ydot) = 0;
  /// dy/dt evaluated at y for a fixed step of length h that starts from y_start, with outflows
  /// limited so that the step never removes more water than y_start holds (fixed-step integrators).
  virtual void limited_derivatives(std::span<const double> y, std::span<const double> y_start, double h,
                                   std::span<double> ydot) = 0;
  /// d(dy/dt)/dy of one particle: states() rows x dynamic_states() columns, row-major.
  virtual void jacobian_block(std::size_t particle, std::span<const double> y_particle, std::span<double> jac) = 0;

  /// Event functions (zero crossings) per particle, e.g. a regime switch or dry-out.
  [[nodiscard]] virtual std::size_t roots_per_particle() const = 0;
  virtual void roots(std::span<const double> y, std::span<double> g) = 0;
  /// Called at a located zero crossing, `time_left_s` before the window ends; returns true when it
  /// changed the particle's state (the integrator must then restart from the new state).
  virtual bool on_root(std::size_t particle, std::size_t which, int direction, double time_left_s,
                       std::span<double> y_particle) = 0;
  /// After a step of any integrator: returns true when it changed the particle's state.
  virtual bool after_step(std::size_t particle, std::span<double> y_particle) = 0;
  /// At the end of a window: applies what on_root() deferred (so that one restart per window and
  /// batch serves all particles that crossed an event in it); true when some state changed.
  virtual bool end_of_window(std::span<double> y) = 0;

  virtual void absolute_tolerances(std::span<double> atol) const = 0;
  /// Per state: 1 for "must stay >= 0", 0 for unconstrained (CVODE constraint convention).
  virtual void constraints(std::span<double> c) const = 0;
};

}  // namespace kiln::particles
