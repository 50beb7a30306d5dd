// The step sequence of the gas: advance() sub-cycles a coupling window in steps whose length the
// Courant number chooses, and each step runs, in this order,
//   the boundary schedules and the gas volume fraction at the end of the step,
//   the gas properties (properties.cpp),
//   the momentum predictor and the pressure projection (equations/momentum, equations/projection),
//   the boundary mass flows (balance_books.cpp),
//   the energy and vapour equations (equations/scalar_transport),
//   the books and the state checks (balance_books.cpp, state_checks.cpp).
// A new transported quantity (a turbulence model's k and epsilon, a species) is one more solve_*
// between the projection and the books; see docs/developing.md, "Where things live in kiln-fluid".
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>

#include "equations/face_kinds.hpp"
#include "equations/momentum.hpp"
#include "equations/projection.hpp"
#include "equations/scalar_transport.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

double FluidSolver::courant(double dt) const {
  const auto& l = grid_.layout();
  double worst = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double inv_h = 1.0 / grid_.h()[d];
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      worst = std::max(worst, std::abs(state_.u[d][static_cast<std::size_t>(p)]) * inv_h);
    });
    // the faces at the upper end of direction d
    std::array<int, 3> c{};
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    c[d] = l.n[d];
    for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
      for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1])
        worst = std::max(worst, std::abs(state_.u[d][static_cast<std::size_t>(l.at(c[0], c[1], c[2]))]) * inv_h);
  }
  // moving walls and inlets drive the flow before the interior velocity has grown
  for (const auto& patch : bc_.patches())
    for (int d = 0; d < 3; ++d) worst = std::max(worst, std::abs(patch.velocity_m_s[d]) / grid_.h()[d]);
  return worst * dt;
}

double FluidSolver::choose_dt(double remaining) {
  const auto& ts = settings_.time;
  if (ts.fixed_step_s > 0.0) {
    const double dt = std::min(ts.fixed_step_s, remaining);
    const double co = courant(ts.fixed_step_s);
    if (co > ts.max_courant)
      throw FluidError(fmt::format(
          "{}: [fluid.time] time_step_s = {:g} s gives a Courant number of {:.3g} (largest |u| dt / h over the "
          "faces, inlets included), above max_courant = {:g}: the lagged convection would not stay stable. Use "
          "time_step_s <= {:.3g} s, or remove time_step_s to let the solver choose the step",
          ts.where.empty() ? "[fluid.time]" : ts.where, ts.fixed_step_s, co, ts.max_courant,
          ts.fixed_step_s * ts.max_courant / co));
    return dt;
  }
  const double rate = courant(1.0);
  double dt = rate > 0.0 ? ts.courant / rate : ts.max_step_s;
  dt = std::min(dt, ts.max_step_s);
  if (last_dt_ > 0.0) dt = std::min(dt, 1.5 * last_dt_);
  if (!std::isfinite(dt)) dt = remaining;
  last_dt_ = dt;  // the step the flow asks for (a shorter landing step does not shrink the next)
  // land on the window end without a sliver step
  if (dt >= remaining) return remaining;
  if (dt > 0.5 * remaining) return 0.5 * remaining;
  return dt;
}

AdvanceReport FluidSolver::advance(double t, double dT) {
  if (std::abs(t - time_) > 1e-9 * std::max(1.0, std::abs(t)))
    throw FluidError(fmt::format("advance({}, {}) called at fluid time {}", t, dT, time_));
  AdvanceReport rep;
  rep.min_dt_s = dT;
  const double t_end = t + dT;
  double elapsed = 0.0;
  while (elapsed < dT * (1.0 - 1e-12)) {
    const double dt = choose_dt(dT - elapsed);
    elapsed += dt;
    step(dt, std::min(1.0, elapsed / dT));
    ++rep.steps;
    rep.max_courant = std::max(rep.max_courant, last_.courant);
    rep.min_dt_s = std::min(rep.min_dt_s, dt);
    rep.max_dt_s = std::max(rep.max_dt_s, dt);
  }
  time_ = t_end;
  eps_window_start_ = eps_window_end_;
  warn_out_of_model_range(time_);
  return rep;
}

void FluidSolver::step(double dt, double fraction_end) {
  // scheduled inlets take their velocity at the end of the step (backward Euler)
  if (bc_.apply_schedules(time_ + dt)) classify_faces(grid_, bc_, state_);
  move_gas_volume_fraction(fraction_end);
  if (gas_->temperature_dependent() || prescribed_.bed_drag || turbulence_) update_properties();
  StepRecord r;
  r.dt_s = dt;
  r.courant = courant(dt);
  predict_momentum(dt, r);
  if (!state_.rho_old.empty()) update_density(dt);
  project_pressure(dt, r);
  book_mass_flows(dt, r);
  if (turbulence_) turbulence_->advance(state_, dt);  // k and epsilon of a transported closure
  if (settings_.energy) heat_capacity_.empty() ? solve_energy(dt, r) : solve_energy_local_cp(dt, r);
  if (settings_.vapour) solve_vapour(dt, r);
  if (settings_.energy) add_latent_heat_to_energy_books(r, dt);
  time_ += dt;
  book_storage(r);
  check_state(r);
  add_to_totals(r);
  last_ = r;
  if (observer_) observer_(r);
}

// The gas volume fraction moves linearly over the window, from its start to the value last set.
void FluidSolver::move_gas_volume_fraction(double fraction_end) {
  // the whole padded array: the face volume fractions of the lowest z faces read the ghost planes
  // below k = 0 (periodic images), which the active-plane range leaves out
  for (std::size_t p = 0; p < state_.eps.size(); ++p) {
    state_.eps_old[p] = state_.eps[p];
    state_.eps[p] = eps_window_start_[p] + fraction_end * (eps_window_end_[p] - eps_window_start_[p]);
  }
}

void FluidSolver::predict_momentum(double dt, StepRecord& r) {
  const auto planes = active_planes(grid_.layout());
  for (int d = 0; d < 3; ++d)
    std::copy(state_.u[d].begin() + static_cast<std::ptrdiff_t>(planes.begin),
              state_.u[d].begin() + static_cast<std::ptrdiff_t>(planes.end),
              u_old_[d].begin() + static_cast<std::ptrdiff_t>(planes.begin));
  ++capped_.steps;
  const SolveReport mom = momentum_->predict(state_, u_old_, dt, settings_.gravity_m_s2, gas_->density());
  r.momentum_iterations = mom.iterations;
  note_solve("momentum", mom, settings_.momentum.max_iterations, settings_.momentum.tolerance, capped_.momentum,
             capped_.momentum_worst);
}

void FluidSolver::project_pressure(double dt, StepRecord& r) {
  if (mass_source_on_) mass_source_ = state_.vapour_source;
  const SolveReport pr = projection_->project(state_, dt, mass_source_on_ ? &mass_source_ : nullptr);
  r.pressure_iterations = pr.iterations;
  r.continuity_error = projection_->continuity_error();
  note_solve("pressure", pr, settings_.pressure.max_iterations, settings_.pressure.relative_tolerance, capped_.pressure,
             capped_.pressure_worst);
}

// The sensible enthalpy, phi = T - T_ref, with the heat source and what the vapour brings above its
// latent heat at T_ref (latent_heat_at_reference, solver/balance.hpp).
void FluidSolver::solve_energy(double dt, StepRecord& r) {
  const auto planes = active_planes(grid_.layout());
  const double cp = gas_->heat_capacity();
  set_energy_diffusion(planes, cp);
  const bool latent = !state_.vapour_source.empty();
  const double L = latent_heat_at_reference();
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double sensible_vapour = state_.vapour_enthalpy_source[p] - (latent ? L * state_.vapour_source[p] : 0.0);
    scalar_source_[p] = (state_.heat_source[p] + sensible_vapour) / cp;
    state_.T[p] -= T_ref;
  }
  const ScalarLedger e =
      scalars_->advance(state_, {ScalarEquation::Quantity::temperature, &state_.T, &gamma_, &scalar_source_, T_ref}, dt);
  for (std::size_t p = planes.begin; p < planes.end; ++p) state_.T[p] += T_ref;
  r.energy = {cp * e.in, cp * e.out, cp * e.wall, cp * e.source, 0.0};
  r.scalar_substeps = e.substeps;
}

// With the heat capacity of the local state (the ideal gas): phi = h = c_bar (T - T_ref) [J/kg],
// c_bar the mean c_p between T_ref and T (GasModel::sensible_heat_capacity), with which each cell's
// enthalpy is stored (heat_capacity_); boundary temperatures enter as their enthalpy. After the
// transport T follows from h by a fixed-point iteration on c_bar(T) (c_p changes by 2.4 % over
// 250-650 K: two iterations leave an error below 1e-6 K), and T = T_ref + h / c_bar with the c_bar
// kept, so that the books' c_bar (T - T_ref) is the transported h to rounding.
void FluidSolver::solve_energy_local_cp(double dt, StepRecord& r) {
  const auto planes = active_planes(grid_.layout());
  set_energy_diffusion(planes, 0.0);  // eps k_eff / c_bar per cell
  const bool latent = !state_.vapour_source.empty();
  const double L = latent_heat_at_reference();
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double sensible_vapour = state_.vapour_enthalpy_source[p] - (latent ? L * state_.vapour_source[p] : 0.0);
    // the low-Mach energy equation's compression work eps d p_0/dt (a closed domain whose pressure
    // rises as it is heated: the first law at constant volume, Paolucci 1982)
    scalar_source_[p] = state_.heat_source[p] + sensible_vapour + state_.eps[p] * thermodynamic_pressure_rate_;
    state_.T[p] = heat_capacity_[p] * (state_.T[p] - T_ref);  // T holds h during the transport
  }
  const std::function<double(double, double)> enthalpy = [&](double T, double Y) {
    return gas_->sensible_heat_capacity(T, Y, T_ref) * (T - T_ref);
  };
  const ScalarLedger e = scalars_->advance(
      state_, {ScalarEquation::Quantity::temperature, &state_.T, &gamma_, &scalar_source_, 0.0, nullptr, nullptr, &enthalpy}, dt);
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double h = state_.T[p];
    double c = heat_capacity_[p];
    for (int it = 0; it < 2; ++it) c = gas_->sensible_heat_capacity(T_ref + h / c, state_.Y[p], T_ref);
    heat_capacity_[p] = c;
    state_.T[p] = T_ref + h / c;
  }
  r.energy = {e.in, e.out, e.wall, e.source, 0.0};
  r.scalar_substeps = e.substeps;
}

void FluidSolver::solve_vapour(double dt, StepRecord& r) {
  set_vapour_diffusion(active_planes(grid_.layout()));
  const ScalarLedger v =
      scalars_->advance(state_, {ScalarEquation::Quantity::vapour, &state_.Y, &gamma_, &state_.vapour_source, 0.0}, dt);
  r.vapour = {v.in, v.out, v.wall, v.source, 0.0};
  r.scalar_substeps = std::max(r.scalar_substeps, v.substeps);
}

}  // namespace kiln::fluid
