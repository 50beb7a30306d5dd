// FluidSolver, built from the scene's [fluid]: the gas model and settings, the boundaries and grid,
// the initial fields, the prescribed sources and turbulence closure, and the equations' solvers, in
// this order (an error names the first key that is wrong). Also the state edits allowed before the
// first step (stop_vapour_transport, state_changed) and the point probe cell_at.
#include <algorithm>
#include <cmath>
#include <spdlog/spdlog.h>

#include "equations/face_kinds.hpp"
#include "equations/limiters.hpp"
#include "equations/momentum.hpp"
#include "equations/projection.hpp"
#include "equations/scalar_transport.hpp"
#include "grid/ghosts.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid {

FluidSolver::FluidSolver(const SceneFile& scene) {
  const auto fluid = scene.table("fluid");
  read_gas_and_grid(fluid);
  set_initial_fields();
  prescribed_ = read_prescribed(fluid, grid_, scene.directory());
  if (const auto t = fluid.optional_table("turbulence"))
    turbulence_ = select<TurbulenceModel>(turbulence_models(), "turbulence", *t);
  if (turbulence_) turbulence_->attach(grid_, bc_, limiter_named(settings_.scalar_limiter), state_);
  choose_vapour_arrays();
  build_equations();
  take_initial_sources();
  const auto& l = grid_.layout();
  spdlog::info("fluid: {} x {} x {} cells ({} gas), spacing {:.4g} x {:.4g} x {:.4g} m, density {:.4g} kg/m3", l.n[0],
               l.n[1], l.n[2], grid_.fluid_cells(), grid_.h()[0], grid_.h()[1], grid_.h()[2], gas_->density());
}

FluidSolver::~FluidSolver() = default;

// The gas model first: its pressure is the reference of the settings' relative humidity and of the
// boundaries' defaults. The boundaries before the grid: they say which directions are periodic.
void FluidSolver::read_gas_and_grid(const Params& fluid) {
  gas_ = select<GasModel>(gas_models(), "gas properties", fluid.table("gas"));
  thermodynamic_pressure_ = gas_->pressure();
  settings_ = read_settings(fluid, gas_->pressure());
  const BoundaryDefaults defaults{settings_.initial_temperature_K, settings_.initial_vapour_mass_fraction, gas_->pressure()};
  const auto cells = fluid.table("grid").numbers("cells", Range::closed(1, 1 << 14), 3);
  const Layout pre = Layout::make({static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])}, 2);
  bc_ = read_boundaries(fluid, pre, defaults);
  grid_ = read_grid(fluid, bc_.periodic_directions());
  read_boundary_patches(fluid, grid_, defaults, bc_);
  block_ = grid_.block();
}

// [fluid.initial] everywhere, the faces classified, no velocity through a blocked face.
void FluidSolver::set_initial_fields() {
  const auto& l = grid_.layout();
  state_.resize(l);
  std::fill(state_.rho.begin(), state_.rho.end(), gas_->density());
  // the arrays of a variable density only when the gas model has one (set_density_of_state)
  if (gas_->density_form() == DensityForm::ideal_gas) state_.rho_old.assign(l.size, 0.0);
  if (gas_->density_form() == DensityForm::boussinesq) state_.rho_buoyancy.assign(l.size, 0.0);
  if (gas_->local_heat_capacity()) heat_capacity_.assign(l.size, gas_->heat_capacity());
  std::fill(state_.T.begin(), state_.T.end(), settings_.initial_temperature_K);
  std::fill(state_.Y.begin(), state_.Y.end(), settings_.initial_vapour_mass_fraction);
  for (int d = 0; d < 3; ++d) {
    std::fill(state_.u[d].begin(), state_.u[d].end(), settings_.initial_velocity_m_s[d]);
    u_old_[d].assign(l.size, 0.0);
  }
  classify_faces(grid_, bc_, state_);
  for (int d = 0; d < 3; ++d)
    for (std::size_t f = 0; f < l.size; ++f)
      if (state_.face[d][f] == FaceKind::blocked) state_.u[d][f] = 0.0;
}

// The vapour's arrays only when it is solved; its mass enters continuity only through an outlet
// (a closed domain of constant density has no room for it).
void FluidSolver::choose_vapour_arrays() {
  for (int d = 0; d < 3 && closed_; ++d)
    closed_ = std::find(state_.face[d].begin(), state_.face[d].end(), FaceKind::outlet) == state_.face[d].end();
  if (!settings_.vapour) release_vapour_arrays();
  mass_source_on_ = settings_.vapour && settings_.vapour_mass_source_in_continuity && !closed_;
  if (settings_.vapour && settings_.vapour_mass_source_in_continuity && closed_)
    spdlog::info("fluid: closed domain (no pressure outlet): vapour sources change the vapour mass fraction but "
                 "not the gas volume (constant density)");
}

// The solvers of the step's equations and their work arrays (step_sequence.cpp).
void FluidSolver::build_equations() {
  const std::size_t size = grid_.layout().size;
  momentum_ = std::make_unique<MomentumPredictor>(grid_, bc_, settings_.momentum);
  projection_ = std::make_unique<Projection>(grid_, bc_, settings_.pressure, gas_->pressure());
  scalars_ = std::make_unique<ScalarTransport>(grid_, bc_, limiter_named(settings_.scalar_limiter));
  gamma_.assign(size, 0.0);
  scalar_source_.assign(size, 0.0);
  mass_source_.assign(mass_source_on_ ? size : 0, 0.0);
  eps_window_start_.assign(size, 1.0);
  eps_window_end_.assign(size, 1.0);
}

// The prescribed sources (all zero in a coupled run) from t = 0: their solid fraction is there
// from the start, and the books start from the storage with it.
void FluidSolver::take_initial_sources() {
  set_particle_sources(prescribed_.view());
  eps_window_start_ = eps_window_end_;
  state_.eps = eps_window_end_;
  state_.eps_old = eps_window_end_;
  state_changed();
}

void FluidSolver::release_vapour_arrays() {
  state_.vapour_source = {};
  state_.diffusivity = {};
  mass_source_ = {};
}

void FluidSolver::stop_vapour_transport() {
  if (time_ != 0.0 || totals_.dt_s != 0.0)
    throw FluidError("the vapour equation can only be switched off before the first step");
  settings_.vapour = false;
  mass_source_on_ = false;
  release_vapour_arrays();
  spdlog::info("fluid: no vapour_source is exchanged: the vapour mass fraction is not solved (it keeps its initial "
               "value; set [fluid] vapour = true to transport it anyway)");
}

void FluidSolver::state_changed() {
  const auto& l = grid_.layout();
  const auto periodic = bc_.periodic_directions();
  for (auto* v : {&state_.T, &state_.Y, &state_.p, &state_.eps, &state_.eps_old, &state_.rho})
    fill_ghosts(l, periodic, *v, GhostRule::copy_nearest);
  for (auto& u : state_.u) fill_periodic(l, periodic, u);
  set_density_of_state();
  update_properties();
  update_mass_fluxes(grid_, state_);
  initial_ = storage();
  totals_ = initial_;
  totals_.mass.stored = initial_.mass.stored;
}

}  // namespace kiln::fluid
