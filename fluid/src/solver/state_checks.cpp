// What the gas state is and whether the solver can go on with it: the checks after every step
// (a state no gas can be in stops the run) and every window (once-per-run warnings where the gas
// leaves its model's range), the linear solves that stopped at their cap, and the point probes
// (cell_at, absolute_pressure, describe_cell) the checks and the outputs name cells with.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "kiln/bridge/fields.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

namespace {
// The density does not see the flow's pressure (constant, or low-Mach): that holds to 5 % in density up to
// Mach 0.3 (isentropic flow of an ideal gas: rho_0 / rho = (1 + (gamma - 1)/2 Ma^2)^(1/(gamma - 1)),
// 1.045 at Ma = 0.3 for gamma = 1.4).
constexpr double max_incompressible_mach = 0.3;
}  // namespace

std::string FluidSolver::describe_cell(std::ptrdiff_t p) const {
  const auto& l = grid_.layout();
  const int k = static_cast<int>(p / l.stride[2]) - l.ghost;
  const int j = static_cast<int>((p % l.stride[2]) / l.stride[1]) - l.ghost;
  const int i = static_cast<int>(p % l.stride[1]) - l.ghost;
  const auto x = grid_.centre(i, j, k);
  return fmt::format("cell ({}, {}, {}) at ({:.4g}, {:.4g}, {:.4g}) m", i, j, k, x[0], x[1], x[2]);
}

// Once per run and cause: the worst cell at the end of the first window where the gas leaves the
// range of the model (checked per window: a step's cost is not raised for it).
void FluidSolver::warn_out_of_model_range(double t) {
  const auto& l = grid_.layout();
  const auto fitted = gas_->fitted_temperatures();
  const bool mach_check = !warned_mach_ && gas_->speed_of_sound(300.0) > 0.0;
  const bool temperature_check = !warned_temperature_ && fitted && settings_.energy;
  if (!mach_check && !temperature_check) return;
  double mach = 0, speed = 0, outside = 0, worst_T = 0;
  std::ptrdiff_t mach_cell = -1, temperature_cell = -1;
  for_each_cell(l, [&](int, int, int, std::ptrdiff_t pp) {
    if (grid_.is_solid(pp)) return;
    const auto p = static_cast<std::size_t>(pp);
    const double T = state_.T[p];
    if (temperature_check) {
      const double beyond = std::max(fitted->first - T, T - fitted->second);
      if (beyond > outside) outside = beyond, worst_T = T, temperature_cell = pp;
    }
    if (!mach_check) return;
    double u2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double u = 0.5 * (state_.u[d][p] + state_.u[d][p + static_cast<std::size_t>(l.stride[d])]);
      u2 += u * u;
    }
    const double m = std::sqrt(u2) / gas_->speed_of_sound(T);
    if (m > mach) mach = m, speed = std::sqrt(u2), mach_cell = pp;
  });
  if (mach_check && mach > max_incompressible_mach) {
    warned_mach_ = true;
    const bool low_mach = gas_->density_form() == DensityForm::ideal_gas;
    spdlog::warn("fluid: the gas reaches Mach {:.2f} ({:.4g} m/s at {:.4g} K) at {} at t = {:.6g} s; the solver takes "
                 "{}, which holds below Mach {}: results there are not reliable (warned once per run)",
                 mach, speed, state_.T[static_cast<std::size_t>(mach_cell)], describe_cell(mach_cell), t,
                 low_mach ? "the density of the gas from its temperature and vapour at the thermodynamic pressure "
                            "(low-Mach: the flow's pressure changes do not compress it)"
                          : "the gas as incompressible (constant density)",
                 max_incompressible_mach);
  }
  if (temperature_check && outside > 0.0) {
    warned_temperature_ = true;
    spdlog::warn("fluid: the gas reaches {:.4g} K at {} at t = {:.6g} s, outside {:.0f}-{:.0f} K, where the gas "
                 "properties were fitted (kiln::air): its viscosity and conductivity there are extrapolated (warned "
                 "once per run)",
                 worst_T, describe_cell(temperature_cell), t, fitted->first, fitted->second);
  }
}

void FluidSolver::note_solve(const char* what, const SolveReport& r, int cap, double tolerance, long& count,
                             double& worst) {
  const bool momentum = std::string_view(what) == "momentum";
  if (!std::isfinite(r.residual) || (momentum && r.residual > 1.0))
    throw FluidError(fmt::format("the {} solver diverged in the step from t = {:.6g} s: relative residual {:.3g} after {} "
                                 "iterations{}",
                                 what, time_, r.residual, r.iterations,
                                 momentum ? " (the velocity changed by more than its own size in one sweep)" : ""));
  // A flow starting from rest has no velocity scale before its first solve, so Gauss-Seidel's absolute
  // criterion runs to the cap although the change is tiny against the velocity it reached: only a
  // residual above the tolerance, relative to the velocity after the solve too, counts as capped.
  if (r.converged || r.residual <= tolerance) return;
  if (count == 0)
    spdlog::warn("fluid: the {} solver stopped at its cap of {} iterations in the step from t = {:.6g} s, at relative "
                 "residual {:.2e} (tolerance {:g}); the step goes on with that solution. Later capped steps are "
                 "counted and reported at the end of the run",
                 what, cap, time_, r.residual, tolerance);
  ++count;
  worst = std::max(worst, r.residual);
}

void FluidSolver::report_capped_solves() const {
  const auto& c = capped_;
  if (c.momentum == 0 && c.pressure == 0) return;
  spdlog::warn("fluid: linear solves that stopped at their iteration cap: momentum in {} of {} steps (worst relative "
               "residual {:.2e}, cap {}), pressure in {} (worst {:.2e}, cap {}); raise [fluid.numerics] "
               "momentum_max_iterations or pressure_max_iterations, or shorten the time step, if the results matter at "
               "that level",
               c.momentum, c.steps, c.momentum_worst, settings_.momentum.max_iterations, c.pressure, c.pressure_worst,
               settings_.pressure.max_iterations);
}

// After every step: a state no gas can be in (the ranges of the bridge catalogue, PROTOCOL.md section
// 5, which the particles would refuse anyway) stops the run here, at the step and cell where it first
// appears, instead of spinning on (a runaway heat source makes the diffusion sub-steps grow without
// bound) or sending it on.
void FluidSolver::check_state(const StepRecord& r) const {
  const auto& l = grid_.layout();
  auto where = [&](std::ptrdiff_t p) { return describe_cell(p); };
  using F = bridge::FieldId;
  constexpr bridge::ValueRange velocity = bridge::catalogue_entry(F::gas_velocity).range,
                               temperature = bridge::catalogue_entry(F::gas_temperature).range,
                               vapour = bridge::catalogue_entry(F::vapour_mass_fraction).range,
                               pressure = bridge::catalogue_entry(F::gas_pressure).range;
  std::string problem;
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t pp) {
    if (!problem.empty() || grid_.is_solid(pp)) return;
    const auto p = static_cast<std::size_t>(pp);
    for (int d = 0; d < 3; ++d)
      if (!velocity.contains(state_.u[d][p]))
        problem = fmt::format("the gas velocity reached {:.4g} m/s at the lower {} face of {}, which must be {}: the "
                              "flow ran away",
                              state_.u[d][p], "xyz"[d], where(pp), velocity.describe("m/s"));
    if (problem.empty() && !pressure.contains(absolute_pressure(i, j, k, p)))
      problem = fmt::format("the absolute pressure reached {:.4g} Pa at {}, which must be {}: the flow ran away",
                            absolute_pressure(i, j, k, p), where(pp), pressure.describe("Pa"));
    if (problem.empty() && settings_.energy && !temperature.contains(state_.T[p]))
      problem = fmt::format("the gas temperature reached {:.4g} K at {}, which must be {}: the heat_source there "
                            "({:.4g} W/m3) {} more heat than the gas can take in one step",
                            state_.T[p], where(pp), temperature.describe("K"), state_.heat_source[p],
                            state_.T[p] < temperature.lowest ? "removes" : "adds");
    if (problem.empty() && settings_.vapour && !vapour.contains(state_.Y[p]))
      problem = fmt::format("the vapour mass fraction reached {:.6g} at {}, which must be {}: the vapour_source there is "
                            "larger than the gas can hold (a negative source removes more vapour than is present)",
                            state_.Y[p], where(pp), vapour.describe(""));
  });
  if (!problem.empty())
    throw FluidError(fmt::format("fluid step to t = {:.6g} s (dt = {:.3g} s, Courant number {:.3g}): {}{}", r.time_s,
                                 r.dt_s, r.courant, problem,
                                 r.courant > 1.0 ? ". The Courant number is large: lower [fluid.time] courant or time_step_s" : ""));
}

// p_0 (the operating pressure; in a closed domain of variable density the thermodynamic pressure that
// keeps its mass) + the solved pressure + the hydrostatic part of a gas of the reference density, which the
// solved pressure leaves out (momentum.hpp).
double FluidSolver::absolute_pressure(int i, int j, int k, std::size_t p) const {
  std::array<double, 3> g = settings_.gravity_m_s2;
  for (int d = 0; d < 3; ++d)
    if (grid_.periodic(d)) g[d] = 0.0;
  const auto x = grid_.centre(i, j, k);
  double hydro = 0.0;
  for (int e = 0; e < 3; ++e) hydro += gas_->density() * g[e] * (x[e] - grid_.origin()[e]);
  return thermodynamic_pressure_ + state_.p[p] + hydro;
}

std::size_t FluidSolver::cell_at(const std::array<double, 3>& x) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>(std::floor((x[d] - grid_.origin()[d]) / grid_.h()[d])), 0, grid_.n()[d] - 1);
  return grid_.layout().compact(c[0], c[1], c[2]);
}

}  // namespace kiln::fluid
