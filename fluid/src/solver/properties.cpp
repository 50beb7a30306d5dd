// The gas properties of a step: viscosity, conductivity and diffusivity from the gas model at the
// local temperature, the effective viscosity with the turbulence closure's eddy viscosity, the bed
// drag of a prescribed packed bed, and the diffusion coefficients of the energy and vapour
// equations (molecular plus turbulent by the Reynolds analogy). A property that depends on the state
// (a variable density, a turbulence model's own fields) is updated here, before the equations use it.
#include <algorithm>
#include <cmath>

#include "equations/face_kinds.hpp"
#include "grid/ghosts.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

// The gas model's density (ideal gas, or the Boussinesq buoyancy density) of each cell's T and Y at
// p_0, ghost planes filled from their neighbours.
void FluidSolver::evaluate_density_into(std::vector<double>& rho, double p0) const {
  const auto& l = grid_.layout();
  const auto r = active_planes(l);
  const std::size_t n = r.end - r.begin;
  gas_->evaluate_density(std::span<const double>(state_.T).subspan(r.begin, n),
                         std::span<const double>(state_.Y).subspan(r.begin, n), p0, std::span<double>(rho).subspan(r.begin, n));
  fill_ghosts(l, bc_.periodic_directions(), rho, GhostRule::copy_nearest);
}

// The ghost cells beyond inlet faces hold the density of the inlet gas (its T and Y at p_0), which
// the inlet's mass flux takes (update_mass_fluxes); the other ghosts keep their cell's density.
void FluidSolver::set_inlet_densities(std::vector<double>& rho, double p0) const {
  const auto& l = grid_.layout();
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) continue;
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    for_each_boundary_face(l, d, [&](int side, const std::array<int, 3>& c, std::size_t f) {
      if (state_.face[d][f] != FaceKind::fixed) return;
      const auto cell = boundary_cell(2 * d + side, c, grid_);
      const auto P = static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2]));
      const auto& patch = bc_.at(2 * d + side, cell[0], cell[1], cell[2]);
      if (patch.type != BoundaryType::inlet) return;
      const double T = patch.temperature_K.value_or(state_.T[P]);
      const double Y = patch.vapour_mass_fraction;
      gas_->evaluate_density(std::span<const double>(&T, 1), std::span<const double>(&Y, 1), p0,
                             std::span<double>(&rho[side == 0 ? f - sd : f], 1));
    });
  }
}

// An initial state (or one edited by hand): an ideal gas takes the density of its T and Y at p_0, and
// a local heat capacity the mean c_p of each cell between T_ref and T.
void FluidSolver::set_density_of_state() {
  if (gas_->density_form() == DensityForm::ideal_gas) {
    evaluate_density_into(state_.rho, thermodynamic_pressure_);
    set_inlet_densities(state_.rho, thermodynamic_pressure_);
  }
  for (std::size_t p = 0; p < heat_capacity_.size(); ++p)
    heat_capacity_[p] = gas_->sensible_heat_capacity(state_.T[p], state_.Y[p], T_ref);
}

// Low-Mach variable density, after the momentum predictor: the density at the end of the step is that
// of the gas state now (T and Y of the step's start, lagged by one step), and the step's projection
// makes the velocity divergence carry the change (projection.hpp). Mass is conserved exactly, the
// equation of state is met one step late. In a closed domain the thermodynamic pressure p_0 follows
// the temperature so that the gas mass stays (Paolucci 1982, Sandia SAND82-8257; Le Quere et al. 2005,
// ESAIM: M2AN 39, 609: p_0 = m / integral of M(Y)/(R T) dV): the density is scaled to keep it, and
// the rate d p_0/dt of the step feeds the energy equation's compression work (solve_energy_local_cp).
void FluidSolver::update_density(double dt) {
  state_.rho_old = state_.rho;
  evaluate_density_into(state_.rho, thermodynamic_pressure_);
  if (!closed_) {
    set_inlet_densities(state_.rho, thermodynamic_pressure_);
    return;
  }
  const double V = grid_.cell_volume();
  double before = 0.0, after = 0.0;
  for_each_cell(grid_.layout(), [&](int, int, int, std::ptrdiff_t pp) {
    if (grid_.is_solid(pp)) return;
    const auto p = static_cast<std::size_t>(pp);
    before += state_.rho_old[p] * state_.eps_old[p] * V;
    after += state_.rho[p] * state_.eps[p] * V;
  });
  const double scale = before / after;
  thermodynamic_pressure_rate_ = (scale - 1.0) * thermodynamic_pressure_ / dt;
  thermodynamic_pressure_ *= scale;
  for (double& rho : state_.rho) rho *= scale;
}

void FluidSolver::update_properties() {
  const auto& l = grid_.layout();
  {
    const auto r = active_planes(l);
    const std::size_t n = r.end - r.begin;
    const auto diffusivity = settings_.vapour ? std::span<double>(state_.diffusivity).subspan(r.begin, n) : std::span<double>{};
    gas_->evaluate(std::span<const double>(state_.T).subspan(r.begin, n), std::span<double>(state_.mu).subspan(r.begin, n),
                   std::span<double>(state_.conductivity).subspan(r.begin, n), diffusivity);
  }
  // The whole array, ghost planes too: the closure adds mu_t everywhere, so a partial copy would let
  // the ghost planes' mu_eff grow by mu_t every step.
  if (!state_.rho_buoyancy.empty()) evaluate_density_into(state_.rho_buoyancy, thermodynamic_pressure_);
  std::copy(state_.mu.begin(), state_.mu.end(), state_.mu_eff.begin());
  if (turbulence_) {
    turbulence_->add_eddy_viscosity(state_, state_.mu_eff);
    turbulence_->set_wall_viscosity(state_, state_.mu_wall);
  }
  if (prescribed_.bed_drag) {
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t pp) {
      const auto p = static_cast<std::size_t>(pp);
      double s2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double uc = 0.5 * (state_.u[d][p] + state_.u[d][p + static_cast<std::size_t>(l.stride[d])]);
        s2 += uc * uc;
      }
      state_.beta[p] = prescribed_.bed_drag->beta(state_.eps[p], state_.mu[p], state_.rho[p], std::sqrt(s2));
    });
    fill_ghosts(l, bc_.periodic_directions(), state_.beta, GhostRule::copy_nearest);
  }
}

// gamma_ = eps k_eff / c_p of the energy equation (phi = T - T_ref). With a turbulence closure
// k_eff = k + c_p mu_t / Pr_t (Reynolds analogy, turbulence/turbulence_model.hpp), mu_t = mu_eff - mu.
// With a local heat capacity (heat_capacity_ not empty) phi is the enthalpy and c_p that of the cell.
void FluidSolver::set_energy_diffusion(IndexRange planes, double cp) {
  const auto cp_at = [&](std::size_t p) { return heat_capacity_.empty() ? cp : heat_capacity_[p]; };
  if (!turbulence_) {
    for (std::size_t p = planes.begin; p < planes.end; ++p) gamma_[p] = state_.eps[p] * state_.conductivity[p] / cp_at(p);
    return;
  }
  const double pr_t = turbulence_->turbulent_prandtl();
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double mu_t = state_.mu_eff[p] - state_.mu[p];
    gamma_[p] = state_.eps[p] * (state_.conductivity[p] + cp_at(p) * mu_t / pr_t) / cp_at(p);
  }
}

// gamma_ = eps rho D_eff of the vapour equation; with a turbulence closure
// rho D_eff = rho D + mu_t / Sc_t (Reynolds analogy for mass, turbulence/turbulence_model.hpp).
void FluidSolver::set_vapour_diffusion(IndexRange planes) {
  if (!turbulence_) {
    for (std::size_t p = planes.begin; p < planes.end; ++p) gamma_[p] = state_.eps[p] * state_.rho[p] * state_.diffusivity[p];
    return;
  }
  const double sc_t = turbulence_->turbulent_schmidt();
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double mu_t = state_.mu_eff[p] - state_.mu[p];
    gamma_[p] = state_.eps[p] * (state_.rho[p] * state_.diffusivity[p] + mu_t / sc_t);
  }
}

}  // namespace kiln::fluid
