#include "ode/fixed_step.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <vector>

namespace kiln::particles {

namespace {

/// Rate of the fastest mode an explicit step must resolve: |d(dH/dt)/dH| of the first dynamic state
/// (the thermal mode, including the evaporative feedback through p_sat(T)). The moisture state is
/// not checked: its rate only falls as the water goes (a receding core's rate ~ m^(1/3) has an
/// unbounded derivative at dry-out), and limited_derivatives() clips every step to the water left.
double fastest_rate(std::span<const double> J) { return std::abs(J[0]); }

// max(a, b) that keeps a NaN in b (std::max(0.0, NaN) is 0.0: a NaN update would pass for converged).
double larger(double a, double b) { return std::isnan(b) || b > a ? b : a; }

class FixedStepIntegrator final : public BatchIntegrator {
 public:
  explicit FixedStepIntegrator(FixedStepSettings s) : settings_(s) {}

  void integrate(OdeBatch& batch, double t0, double t1, std::span<double> y) override {
    if (t1 <= t0) return;
    const auto steps = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((t1 - t0) / settings_.step_s * (1 - 1e-12))));
    const double h = (t1 - t0) / static_cast<double>(steps);
    resize(batch, y.size());
    window_start_s_ = t0;
    if (!settings_.implicit) check_explicit_stability(batch, y, h);
    for (std::size_t k = 0; k < steps; ++k) {
      if (settings_.implicit) {
        implicit_step(batch, y, h, 0);
      } else {
        explicit_step(batch, y, h);
        if (start_was_finite_) require_finite(batch, y, t0 + static_cast<double>(k + 1) * h, h);
      }
    }
    batch.end_of_window(y);
  }

  void reset() override {}
  [[nodiscard]] IntegrationStats stats() const override { return stats_; }

 private:
  void resize(const OdeBatch& batch, std::size_t n) {
    start_.resize(n);
    ydot_.resize(n);
    jac_.resize(batch.particles() * batch.states() * batch.dynamic_states());
  }

  void jacobians(OdeBatch& batch, std::span<const double> y) {
    const std::size_t s = batch.states(), d = batch.dynamic_states();
    for (std::size_t p = 0; p < batch.particles(); ++p)
      batch.jacobian_block(p, y.subspan(p * s, s), {jac_.data() + p * s * d, s * d});
    ++stats_.jacobian_evaluations;
  }

  void check_explicit_stability(OdeBatch& batch, std::span<const double> y, double h) {
    jacobians(batch, y);
    // A Jacobian that is not finite at the window's start comes from the inputs (a gas that is not a
    // number), not from the step: the core's guard names the particle then, require_finite does not.
    start_was_finite_ = std::ranges::all_of(jac_, [](double v) { return std::isfinite(v); });
    const std::size_t s = batch.states(), d = batch.dynamic_states();
    for (std::size_t p = 0; p < batch.particles(); ++p) {
      const double rho = fastest_rate({jac_.data() + p * s * d, s * d});
      if (h * rho > 2.0)
        throw std::runtime_error(fmt::format(
            "[integrator] explicit_euler: sub-step {:.3g} s exceeds the stability limit {:.3g} s of particle {} "
            "(its fastest time scale is {:.3g} s); set [integrator] step_s <= {:.3g} or use implicit_euler or cvode",
            h, 2.0 / rho, p, 1.0 / rho, 2.0 / rho));
    }
  }

  bool start_was_finite_ = true;

  // The stability limit is checked at each window's start; a particle that gets stiffer inside the
  // window (it heats up, dries out) can still make the explicit step diverge. A state that is no longer
  // finite is then refused naming the setting, not reported as a broken balance (tests/extremes: an
  // 83 um bead in 1500 K gas at steps of 2.5e-4 s).
  static void require_finite(const OdeBatch& batch, std::span<const double> y, double t, double h) {
    const auto bad = std::ranges::find_if(y, [](double v) { return !std::isfinite(v); });
    if (bad == y.end()) return;
    const auto particle = static_cast<std::size_t>(bad - y.begin()) / batch.states();
    throw std::runtime_error(fmt::format(
        "[integrator] explicit_euler: the state of particle {} of its integration batch is no longer finite at "
        "t = {:.6g} s: the sub-step {:.3g} s exceeded its stability limit inside the window (the particle got "
        "stiffer as it heated or dried); set a smaller [integrator] step_s or use implicit_euler or cvode",
        particle, t, h));
  }

  void explicit_step(OdeBatch& batch, std::span<double> y, double h) {
    std::copy(y.begin(), y.end(), start_.begin());
    batch.limited_derivatives(y, start_, h, ydot_);
    ++stats_.rhs_evaluations;
    finish_step(batch, y, h);
  }

  // y_new = y + h f(y_new); where Newton does not converge (a particle drying out inside the step,
  // say) the step is split in halves, down to 1/4096 of the sub-step.
  void implicit_step(OdeBatch& batch, std::span<double> y, double h, int depth) {
    std::copy(y.begin(), y.end(), start_.begin());
    if (newton(batch, y, h)) {
      finish_step(batch, y, h);
      return;
    }
    std::copy(start_.begin(), start_.end(), y.begin());
    ++stats_.nonlinear_failures;
    if (depth >= 12)
      throw std::runtime_error(fmt::format("[integrator] implicit_euler: Newton does not converge in the window from "
                                           "t = {:.6g} s even at a sub-step of {:.3g} s (the step halved {} times); "
                                           "use cvode or a smaller step_s",
                                           window_start_s_, h, depth));
    implicit_step(batch, y, 0.5 * h, depth + 1);
    implicit_step(batch, y, 0.5 * h, depth + 1);
  }

  // Ends every step with y = start + h f(y*), f(y*) in ydot_ (explicit: y* = start; implicit: the
  // Newton iterate whose residual was within tolerance): the ledgers' linear invariants then hold to
  // round-off, and an implicit step ends where Newton found its solution (within the tolerance),
  // also where f changes by orders of magnitude within the tolerance (W ~ m^(1/3) near dry-out).
  void finish_step(OdeBatch& batch, std::span<double> y, double h) {
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = start_[i] + h * ydot_[i];
    const std::size_t s = batch.states();
    for (std::size_t p = 0; p < batch.particles(); ++p) batch.after_step(p, y.subspan(p * s, s));
    ++stats_.steps;
  }

  // Finite-difference Jacobian of the function Newton actually solves (the limited derivatives),
  // all particles perturbed at once since their blocks are independent: d + 1 batch evaluations.
  void limited_jacobians(OdeBatch& batch, std::span<const double> y, double h) {
    const std::size_t n = batch.particles(), s = batch.states(), d = batch.dynamic_states();
    shifted_.assign(y.begin(), y.end());
    shifted_dot_.resize(y.size());
    batch.limited_derivatives(y, start_, h, ydot_);
    for (std::size_t k = 0; k < d; ++k) {
      std::copy(y.begin(), y.end(), shifted_.begin());
      for (std::size_t p = 0; p < n; ++p) {
        const std::size_t i = p * s + k;
        step_[p] = 1e-7 * std::max(std::abs(y[i]), 1e6 * atol_[i]);  // atol = 1e-6 x the state's scale
        shifted_[i] += step_[p];
      }
      batch.limited_derivatives(shifted_, start_, h, shifted_dot_);
      for (std::size_t p = 0; p < n; ++p)
        for (std::size_t row = 0; row < s; ++row)
          jac_[p * s * d + row * d + k] = (shifted_dot_[p * s + row] - ydot_[p * s + row]) / step_[p];
    }
    stats_.rhs_evaluations += static_cast<std::int64_t>(d + 1);
    ++stats_.jacobian_evaluations;
  }

  // Newton on y = start + h f_limited(y) for the dynamic states, one 1x1 or 2x2 system per particle,
  // until every particle's update and residual are within 1e-6 of its states and their scales. On
  // success ydot_ holds f_limited at the iterate whose residual passed (see finish_step).
  bool newton(OdeBatch& batch, std::span<double> y, double h) {
    const std::size_t n = batch.particles(), s = batch.states(), d = batch.dynamic_states();
    atol_.resize(y.size());
    constraint_.resize(y.size());
    step_.resize(n);
    batch.absolute_tolerances(atol_);
    batch.constraints(constraint_);
    for (int iteration = 0; iteration < 10; ++iteration) {
      limited_jacobians(batch, y, h);  // also leaves the limited derivatives at y in ydot_
      double worst = 0;
      for (std::size_t p = 0; p < n; ++p) worst = larger(worst, newton_update(p, s, d, h, y));
      if (!std::isfinite(worst)) return false;
      if (worst < 1.0) return true;
    }
    return false;
  }

  // One Newton update of particle p; returns the larger of the update and the residual it started
  // from, relative to the tolerances. The residual counts: near dry-out a receding core's rate goes
  // as m^(1/3), whose slope is unbounded, so updates become tiny while y is still far from solving
  // the step (a bead then kept 1.5e-8 kg of water 1.58 K above the gas for 10,000 s, issue 13).
  // A constrained state (moisture >= 0) that an update would take below zero goes halfway to zero
  // instead: its root lies above zero, and from below it Newton on the concave m - m0 + h W(m)
  // climbs to it; clipped to zero, it stayed at zero with W(0) = 0.
  double newton_update(std::size_t p, std::size_t s, std::size_t d, double h, std::span<double> y) {
    const double* J = jac_.data() + p * s * d;
    double r[2], dx[2];
    for (std::size_t k = 0; k < d; ++k) r[k] = y[p * s + k] - start_[p * s + k] - h * ydot_[p * s + k];
    if (d == 1) {
      dx[0] = r[0] / (1 - h * J[0]);
    } else {
      const double a = 1 - h * J[0], b = -h * J[1], c = -h * J[2], e = 1 - h * J[3];
      const double det = a * e - b * c;
      dx[0] = (e * r[0] - b * r[1]) / det;
      dx[1] = (a * r[1] - c * r[0]) / det;
    }
    double worst = 0;
    for (std::size_t k = 0; k < d; ++k) {
      double& v = y[p * s + k];
      const double next = v - dx[k];
      const bool constrained = constraint_[p * s + k] > 0;
      v = constrained && next < 0 ? 0.5 * v : next;
      const double size = std::max(std::abs(dx[k]), std::abs(r[k])) / (atol_[p * s + k] + 1e-6 * std::abs(v));
      worst = larger(worst, size);
    }
    return worst;
  }

  FixedStepSettings settings_;
  double window_start_s_ = 0;  // for the refusal's message
  std::vector<double> start_, ydot_, jac_, atol_, constraint_, shifted_, shifted_dot_, step_;
  IntegrationStats stats_;
};

}  // namespace

FixedStepFactory::FixedStepFactory(const Params& p, bool implicit) {
  settings_.step_s = p.number("step_s", Range::positive());
  settings_.implicit = implicit;
}

std::unique_ptr<BatchIntegrator> FixedStepFactory::make() const {
  return std::make_unique<FixedStepIntegrator>(settings_);
}

std::unique_ptr<IntegratorFactory> make_explicit_euler(const Params& p) {
  return std::make_unique<FixedStepFactory>(p, false);
}

std::unique_ptr<IntegratorFactory> make_implicit_euler(const Params& p) {
  return std::make_unique<FixedStepFactory>(p, true);
}

}  // namespace kiln::particles
