#pragma once
// kiln's gas-phase solver: the API the coupling (and prescribed mode) drives.
//
//   FluidSolver fluid(scene);                       // reads [fluid]
//   const CartesianBlock& b = fluid.cells();        // announce once: origin, spacing, counts, solid mask
//   loop over windows [t, t + dT]:
//     GasFields g = fluid.gas_fields();             // per-cell gas state at t (compact, x fastest)
//     ... particles advance, accumulate window-averaged sources ...
//     fluid.set_particle_sources(sources);          // ParticleSources: a span per source field id
//     fluid.advance(t, dT);                         // sub-cycles its own steps inside the window
//
// See docs/fluid.md for the equations, the scene keys and the field names. The class is one object
// whose methods live by role: fluid_solver.cpp (the exchange: sources in, gas fields out),
// build_from_scene.cpp, step_sequence.cpp (advance and the step), properties.cpp, balance_books.cpp,
// state_checks.cpp and restart_state.cpp; docs/developing.md, "Where things live in kiln-fluid".
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "gas_properties/gas_model.hpp"
#include "grid/grid.hpp"
#include "kiln/io/restart_io.hpp"
#include "kiln/scene/scene_file.hpp"
#include "solver/balance.hpp"
#include "solver/settings.hpp"
#include "sources/particle_sources.hpp"
#include "sources/prescribed.hpp"
#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {

class MomentumPredictor;
class Projection;
class ScalarTransport;

/// A setting or a state the solver cannot run with (unstable time step, NaN, out-of-range scalar).
class FluidError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Cell-centred gas fields, compact cell order; vectors interleaved (x, y, z per cell): one span
/// per gas field of the bridge catalogue (gas_velocity() interstitial, gas_viscosity() molecular,
/// gas_pressure() absolute).
using GasFields = bridge::GasViews;

/// Linear solves that stopped at their iteration cap without reaching their tolerance. Such a step
/// goes on with the solution reached (the projection still enforces continuity); the first one is
/// logged as a warning, the rest counted for report_capped_solves(). A solve that diverges (a
/// non-finite residual, or a momentum change larger than the velocity itself) stops the run.
struct CappedSolves {
  long steps = 0;        // steps taken
  long momentum = 0;     // of them, with the momentum predictor at its cap
  long pressure = 0;     // with the pressure solver at its cap
  double momentum_worst = 0.0, pressure_worst = 0.0;  // the largest relative residual left
};

struct AdvanceReport {
  int steps = 0;
  double max_courant = 0.0;
  double min_dt_s = 0.0;
  double max_dt_s = 0.0;
};

class FluidSolver {
 public:
  /// Builds grid, boundaries, gas model, prescribed sources and settings from the scene's [fluid].
  explicit FluidSolver(const SceneFile& scene);
  ~FluidSolver();
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;

  [[nodiscard]] const CartesianBlock& cells() const { return block_; }
  /// Window-averaged sources for the next advance(); see sources/particle_sources.hpp.
  void set_particle_sources(const ParticleSources& sources);
  /// One source field; throws for a size that is not cells x components.
  void set_particle_source(bridge::FieldId field, std::span<const double> values);
  /// The same by canonical name; throws for a name that is no source field.
  void set_particle_source(std::string_view name, std::span<const double> values);
  /// Before the first advance(): the particles are there from the start, so the gas volume fraction
  /// at t = 0 is 1 minus this (instead of moving there from 1 over the first window). Restarts the
  /// ledger: initial() is the storage with this volume fraction.
  void set_initial_solid_fraction(std::span<const double> solid_volume_fraction);
  /// Advances from t to t + dT (t must equal time()); the solid volume fraction moves linearly
  /// from its previous value to the one last set over the window.
  AdvanceReport advance(double t, double dT);
  [[nodiscard]] GasFields gas_fields() const;

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] const StepRecord& last_step() const { return last_; }
  /// Sum over all steps so far (stored = current); imbalance relative to the initial storage.
  [[nodiscard]] const StepRecord& totals() const { return totals_; }
  [[nodiscard]] const StepRecord& initial() const { return initial_; }
  void on_step(std::function<void(const StepRecord&)> observer) { observer_ = std::move(observer); }
  [[nodiscard]] const CappedSolves& capped_solves() const { return capped_; }
  /// One warning line with the counts of capped solves since the start, when there were any.
  void report_capped_solves() const;

  // Standalone and test access.
  [[nodiscard]] const Grid& grid() const { return grid_; }
  [[nodiscard]] const Boundaries& boundaries() const { return bc_; }
  [[nodiscard]] const FluidSettings& settings() const { return settings_; }
  /// Whether the vapour mass fraction is transported; without it the vapour source, diffusivity and
  /// continuity source arrays are not allocated and Y keeps its initial field.
  [[nodiscard]] bool solves_vapour() const noexcept { return settings_.vapour; }
  /// Before the first step: no vapour equation from now on (the coupled run when no vapour_source is
  /// exchanged and [fluid] vapour is not set).
  void stop_vapour_transport();
  [[nodiscard]] const GasModel& gas() const { return *gas_; }
  /// p_0 [Pa], the pressure the solved pressure is relative to: the gas model's operating pressure,
  /// or in a closed domain of ideal gas the thermodynamic pressure that keeps the gas mass.
  [[nodiscard]] double thermodynamic_pressure() const { return thermodynamic_pressure_; }
  [[nodiscard]] FlowState& state() { return state_; }
  [[nodiscard]] const FlowState& state() const { return state_; }
  /// Call after editing state() by hand (initial fields in tests): refreshes ghosts, fluxes, storage.
  void state_changed();
  /// Everything the solver carries from one step to the next (the fields, the previous velocities
  /// and time step, the window's gas volume fractions, time and books), by name, for restart files.
  /// restore() takes what restart_state() gave (of the same scene) and continues bit for bit.
  [[nodiscard]] restart::Arrays restart_state() const;
  void restore(const restart::Arrays& saved);
  /// Absolute pressure at a point's cell, and other point probes (nearest cell).
  [[nodiscard]] std::size_t cell_at(const std::array<double, 3>& x_m) const;

 private:
  // build_from_scene.cpp
  void read_gas_and_grid(const Params& fluid);
  void set_initial_fields();
  void choose_vapour_arrays();
  void build_equations();
  void take_initial_sources();
  void release_vapour_arrays();
  // step_sequence.cpp
  void step(double dt, double window_fraction_end);
  double choose_dt(double remaining);
  double courant(double dt) const;
  void move_gas_volume_fraction(double window_fraction_end);
  void predict_momentum(double dt, StepRecord& r);
  void project_pressure(double dt, StepRecord& r);
  void solve_energy(double dt, StepRecord& r);
  void solve_energy_local_cp(double dt, StepRecord& r);
  void solve_vapour(double dt, StepRecord& r);
  // properties.cpp
  void update_properties();
  void update_density(double dt);
  void evaluate_density_into(std::vector<double>& rho, double p0) const;
  void set_inlet_densities(std::vector<double>& rho, double p0) const;
  void set_density_of_state();
  void set_energy_diffusion(IndexRange planes, double cp);
  void set_vapour_diffusion(IndexRange planes);
  // balance_books.cpp
  StepRecord storage() const;
  void book_mass_flows(double dt, StepRecord& r) const;
  void add_latent_heat_to_energy_books(StepRecord& r, double dt) const;
  void book_storage(StepRecord& r) const;
  void add_to_totals(const StepRecord& r);
  // state_checks.cpp
  void check_state(const StepRecord& r) const;
  void warn_out_of_model_range(double t_s);
  void note_solve(const char* what, const SolveReport& r, int cap, double tolerance, long& count, double& worst);
  [[nodiscard]] std::string describe_cell(std::ptrdiff_t padded_index) const;
  [[nodiscard]] double absolute_pressure(int i, int j, int k, std::size_t p) const;
  // restart_state.cpp
  template <class Self>
  static auto restart_arrays(Self& self);
  // fluid_solver.cpp (the exchange with the particles)
  void check_source_values(bridge::FieldId field, std::span<const double> values, std::size_t comps) const;

  // the problem, as the scene gives it
  FluidSettings settings_;
  std::unique_ptr<GasModel> gas_;
  Grid grid_;
  Boundaries bc_;
  CartesianBlock block_;
  FlowState state_;
  PrescribedSources prescribed_;
  // the closure and the equations of a step: a new model or equation adds its own here
  std::unique_ptr<TurbulenceModel> turbulence_;
  std::unique_ptr<MomentumPredictor> momentum_;
  std::unique_ptr<Projection> projection_;
  std::unique_ptr<ScalarTransport> scalars_;
  // the step's work arrays, and the gas volume fraction at the start and end of the window
  std::array<std::vector<double>, 3> u_old_;
  std::vector<double> eps_window_start_, eps_window_end_, gamma_, scalar_source_, mass_source_;
  std::vector<double> heat_capacity_;  // c_bar per cell, J/(kg K), with a local heat capacity; else empty
  bool closed_ = true;
  bool warned_mach_ = false, warned_temperature_ = false;  // said once per run
  bool mass_source_on_ = false;
  double time_ = 0.0;
  double last_dt_ = 0.0;
  double thermodynamic_pressure_ = 0.0;  // p_0 [Pa]: the operating pressure, or a closed domain's (ideal gas)
  double thermodynamic_pressure_rate_ = 0.0;  // d p_0 / dt of the step [Pa/s], 0 with an outlet
  // the books and the count of capped solves
  StepRecord last_, totals_, initial_;
  CappedSolves capped_;
  std::function<void(const StepRecord&)> observer_;
  mutable bridge::PerField<bridge::Direction::fluid_to_particles, std::vector<double>> out_;
};

}  // namespace kiln::fluid
