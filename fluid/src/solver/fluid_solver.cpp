#include "solver/fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "equations/face_kinds.hpp"
#include "equations/momentum.hpp"
#include "equations/projection.hpp"
#include "equations/scalar_transport.hpp"
#include "grid/ghosts.hpp"
#include "kiln/bridge/fields.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::fluid {

namespace {
constexpr double T_ref = constants::enthalpy_reference_temperature;
// The density is constant: the gas is taken as incompressible, which holds to 5 % in density up to
// Mach 0.3 (isentropic flow of an ideal gas: rho_0 / rho = (1 + (gamma - 1)/2 Ma^2)^(1/(gamma - 1)),
// 1.045 at Ma = 0.3 for gamma = 1.4).
constexpr double max_incompressible_mach = 0.3;

// The particles send the vapour's enthalpy relative to liquid water at T_ref (bridge/PROTOCOL.md
// section 5: c_l (T_p - T_ref) + L(T_p)), so it holds the latent heat. The gas keeps that latent
// heat with its vapour, not in its temperature: the mixture enthalpy is c_p (T - T_ref) + Y L(T_ref)
// (Bird, Stewart & Lightfoot, Transport Phenomena, 2nd ed., eq. 19.3-4 with the enthalpy of each
// species from a common reference), and the vapour equation carries the Y L(T_ref) part. The energy
// equation, whose variable is the sensible part, therefore takes vapour_enthalpy_source minus
// L(T_ref) vapour_source: only what the vapour brings above its own latent heat at T_ref.
double latent_heat_at_reference() {
  static const double L = water::latent_heat(T_ref);
  return L;
}
}  // namespace

FluidSolver::FluidSolver(const SceneFile& scene) {
  const auto fluid = scene.table("fluid");
  gas_ = select<GasModel>(gas_models(), "gas properties", fluid.table("gas"));
  settings_ = read_settings(fluid, gas_->pressure());
  const BoundaryDefaults defaults{settings_.initial_temperature_K, settings_.initial_vapour_mass_fraction, gas_->pressure()};
  const auto cells = fluid.table("grid").numbers("cells", Range::closed(1, 1 << 14), 3);
  const Layout pre = Layout::make({static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])}, 2);
  bc_ = read_boundaries(fluid, pre, defaults);
  grid_ = read_grid(fluid, bc_.periodic_directions());
  read_boundary_patches(fluid, grid_, defaults, bc_);
  block_ = grid_.block();
  const auto& l = grid_.layout();
  state_.resize(l);
  std::fill(state_.rho.begin(), state_.rho.end(), gas_->density());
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
  prescribed_ = read_prescribed(fluid, grid_, scene.directory());
  if (const auto t = fluid.optional_table("turbulence"))
    turbulence_ = select<TurbulenceModel>(turbulence_models(), "turbulence", *t);
  for (int d = 0; d < 3 && closed_; ++d)
    closed_ = std::find(state_.face[d].begin(), state_.face[d].end(), FaceKind::outlet) == state_.face[d].end();
  if (!settings_.vapour) release_vapour_arrays();
  mass_source_on_ = settings_.vapour && settings_.vapour_mass_source_in_continuity && !closed_;
  if (settings_.vapour && settings_.vapour_mass_source_in_continuity && closed_)
    spdlog::info("fluid: closed domain (no pressure outlet): vapour sources change the vapour mass fraction but "
                 "not the gas volume (constant density)");
  momentum_ = std::make_unique<MomentumPredictor>(grid_, bc_, settings_.momentum);
  projection_ = std::make_unique<Projection>(grid_, bc_, settings_.pressure, gas_->pressure());
  scalars_ = std::make_unique<ScalarTransport>(grid_, bc_, limiter_named(settings_.scalar_limiter));
  gamma_.assign(l.size, 0.0);
  scalar_source_.assign(l.size, 0.0);
  mass_source_.assign(mass_source_on_ ? l.size : 0, 0.0);
  eps_window_start_.assign(l.size, 1.0);
  eps_window_end_.assign(l.size, 1.0);
  set_particle_sources(prescribed_.view());
  eps_window_start_ = eps_window_end_;
  state_.eps = eps_window_end_;
  state_.eps_old = eps_window_end_;
  state_changed();
  spdlog::info("fluid: {} x {} x {} cells ({} gas), spacing {:.4g} x {:.4g} x {:.4g} m, density {:.4g} kg/m3", l.n[0],
               l.n[1], l.n[2], grid_.fluid_cells(), grid_.h()[0], grid_.h()[1], grid_.h()[2], gas_->density());
}

FluidSolver::~FluidSolver() = default;

void FluidSolver::set_particle_source(std::string_view name, std::span<const double> values) {
  const auto field = bridge::find_field(name);
  if (!field || !ParticleSources::holds(*field)) throw FluidError(fmt::format("unknown particle source field '{}'", name));
  set_particle_source(*field, values);
}

void FluidSolver::set_particle_source(bridge::FieldId field, std::span<const double> values) {
  using enum bridge::FieldId;
  const auto& l = grid_.layout();
  const std::size_t n = l.cells();
  const auto comps = static_cast<std::size_t>(bridge::catalogue_entry(field).components);
  if (!values.empty() && values.size() != n * comps)
    throw FluidError(fmt::format("particle source '{}' has {} values; the fluid has {} cells x {} components",
                                 bridge::name_of(field), values.size(), n, comps));
  check_source_values(field, values, comps);
  auto scatter = [&](std::vector<double>& dst, std::size_t comp) {
    for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
      dst[static_cast<std::size_t>(p)] = values.empty() ? 0.0 : values[comps * l.compact(i, j, k) + comp];
    });
  };
  switch (field) {
    case solid_volume_fraction:
      if (values.empty()) return;  // unchanged
      for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
        eps_window_end_[static_cast<std::size_t>(p)] = 1.0 - values[l.compact(i, j, k)];
      });
      fill_ghosts(l, bc_.periodic_directions(), eps_window_end_, GhostRule::copy_nearest);
      return;
    case drag_coefficient: return scatter(state_.beta, 0);
    case drag_momentum_explicit:
      for (std::size_t c = 0; c < 3; ++c) scatter(state_.drag_explicit[c], c);
      return;
    case heat_source: return scatter(state_.heat_source, 0);
    case vapour_source:
      // The vapour equation needs it, and the energy equation its latent heat (latent_heat_at_reference).
      if (!settings_.vapour && !(settings_.energy && !values.empty())) return;
      if (state_.vapour_source.empty()) state_.vapour_source.assign(l.size, 0.0);
      return scatter(state_.vapour_source, 0);
    case vapour_enthalpy_source: return scatter(state_.vapour_enthalpy_source, 0);
    default: throw FluidError(fmt::format("'{}' is no particle source", bridge::name_of(field)));
  }
}

// Every source a run takes (from the particles through the bridge, or prescribed in the scene or a
// file) is checked against the range of its field in the bridge catalogue (PROTOCOL.md section 5),
// so that both paths refuse the same values with the same words.
void FluidSolver::check_source_values(bridge::FieldId field, std::span<const double> values, std::size_t comps) const {
  const auto& entry = bridge::catalogue_entry(field);
  const auto bad = bridge::first_value_outside(values, entry.range);
  if (!bad) return;
  const auto& l = grid_.layout();
  const std::size_t c = *bad / comps;
  const int i = static_cast<int>(c % static_cast<std::size_t>(l.n[0]));
  const int j = static_cast<int>(c / static_cast<std::size_t>(l.n[0]) % static_cast<std::size_t>(l.n[1]));
  const int k = static_cast<int>(c / (static_cast<std::size_t>(l.n[0]) * static_cast<std::size_t>(l.n[1])));
  throw FluidError(fmt::format("particle source {}{} = {} at cell {} ({}, {}, {}), which must be {}{}", entry.name,
                               comps == 3 ? fmt::format("[{}]", "xyz"[*bad % 3]) : std::string(), values[*bad], c, i, j,
                               k, entry.range.describe(entry.unit),
                               field == bridge::FieldId::solid_volume_fraction ? ": the gas needs a volume fraction above 0" : ""));
}

void FluidSolver::set_particle_sources(const ParticleSources& s) {
  for (const auto field : ParticleSources::ids()) set_particle_source(field, s[field]);
  const auto periodic = bc_.periodic_directions();
  for (auto* v : {&state_.beta, &state_.heat_source, &state_.vapour_source, &state_.vapour_enthalpy_source})
    if (!v->empty()) fill_ghosts(grid_.layout(), periodic, *v, GhostRule::copy_nearest);
  for (auto& v : state_.drag_explicit) fill_ghosts(grid_.layout(), periodic, v, GhostRule::copy_nearest);
}

void FluidSolver::set_initial_solid_fraction(std::span<const double> phi) {
  if (time_ != 0.0 || totals_.dt_s != 0.0)
    throw FluidError(fmt::format("the initial solid volume fraction can only be set before the first step (fluid time {} s)",
                                 time_));
  set_particle_source(bridge::FieldId::solid_volume_fraction, phi);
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
  update_properties();
  update_mass_fluxes(grid_, state_);
  initial_ = storage();
  totals_ = initial_;
  totals_.mass.stored = initial_.mass.stored;
}

std::size_t FluidSolver::cell_at(const std::array<double, 3>& x) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d)
    c[d] = std::clamp(static_cast<int>(std::floor((x[d] - grid_.origin()[d]) / grid_.h()[d])), 0, grid_.n()[d] - 1);
  return grid_.layout().compact(c[0], c[1], c[2]);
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
  std::copy(state_.mu.begin(), state_.mu.end(), state_.mu_eff.begin());
  if (turbulence_) turbulence_->add_eddy_viscosity(state_, state_.mu_eff);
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
void FluidSolver::set_energy_diffusion(IndexRange planes, double cp) {
  if (!turbulence_) {
    for (std::size_t p = planes.begin; p < planes.end; ++p) gamma_[p] = state_.eps[p] * state_.conductivity[p] / cp;
    return;
  }
  const double pr_t = turbulence_->turbulent_prandtl();
  for (std::size_t p = planes.begin; p < planes.end; ++p) {
    const double mu_t = state_.mu_eff[p] - state_.mu[p];
    gamma_[p] = state_.eps[p] * (state_.conductivity[p] + cp * mu_t / pr_t) / cp;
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

StepRecord FluidSolver::storage() const {
  StepRecord r;
  const double V = grid_.cell_volume();
  const double cp = gas_->heat_capacity();
  double m = 0.0, e = 0.0, v = 0.0;
  const bool latent = settings_.energy && settings_.vapour;  // the energy books hold the vapour's latent heat
  const double L = latent_heat_at_reference();
  for_each_cell(grid_.layout(), [&](int, int, int, std::ptrdiff_t pp) {
    if (grid_.is_solid(pp)) return;
    const auto p = static_cast<std::size_t>(pp);
    const double mass = state_.rho[p] * state_.eps[p] * V;
    m += mass;
    e += mass * (cp * (state_.T[p] - T_ref) + (latent ? L * state_.Y[p] : 0.0));
    v += mass * state_.Y[p];
  });
  r.mass.stored = m;
  r.energy.stored = e;
  r.vapour.stored = v;
  r.time_s = time_;
  return r;
}

// The energy books count the mixture enthalpy c_p (T - T_ref) + Y L(T_ref) (latent_heat_at_reference),
// so that they add up to what the particles sent: the vapour's fluxes and source, times L(T_ref),
// join the sensible ones. Without the vapour equation the evaporated vapour is not kept: its latent
// heat is booked as a source that leaves the gas at once (energy out).
void FluidSolver::add_latent_heat_to_energy_books(StepRecord& r, double dt) const {
  const double L = latent_heat_at_reference();
  if (settings_.vapour) {
    r.energy.in += L * r.vapour.in;
    r.energy.out += L * r.vapour.out;
    r.energy.wall += L * r.vapour.wall;
    r.energy.source += L * r.vapour.source;
    return;
  }
  if (state_.vapour_source.empty()) return;
  const double V = grid_.cell_volume();
  double vapour_kg = 0.0;
  for_each_cell(grid_.layout(), [&](int, int, int, std::ptrdiff_t p) {
    if (!grid_.is_solid(p)) vapour_kg += state_.vapour_source[static_cast<std::size_t>(p)] * V * dt;
  });
  r.energy.source += L * vapour_kg;
  r.energy.out += L * vapour_kg;
}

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
  const auto& l = grid_.layout();
  const double V = grid_.cell_volume();
  const auto planes = active_planes(l);
  // scheduled inlets take their velocity at the end of the step (backward Euler)
  if (bc_.apply_schedules(time_ + dt)) classify_faces(grid_, bc_, state_);
  // the whole padded array: the face volume fractions of the lowest z faces read the ghost planes
  // below k = 0 (periodic images), which the active-plane range leaves out
  for (std::size_t p = 0; p < state_.eps.size(); ++p) {
    state_.eps_old[p] = state_.eps[p];
    state_.eps[p] = eps_window_start_[p] + fraction_end * (eps_window_end_[p] - eps_window_start_[p]);
  }
  if (gas_->temperature_dependent() || prescribed_.bed_drag || turbulence_) update_properties();
  StepRecord r;
  r.dt_s = dt;
  r.courant = courant(dt);
  for (int d = 0; d < 3; ++d)
    std::copy(state_.u[d].begin() + static_cast<std::ptrdiff_t>(planes.begin),
              state_.u[d].begin() + static_cast<std::ptrdiff_t>(planes.end),
              u_old_[d].begin() + static_cast<std::ptrdiff_t>(planes.begin));
  ++capped_.steps;
  const SolveReport mom = momentum_->predict(state_, u_old_, dt, settings_.gravity_m_s2, gas_->density());
  r.momentum_iterations = mom.iterations;
  note_solve("momentum", mom, settings_.momentum.max_iterations, settings_.momentum.tolerance, capped_.momentum,
             capped_.momentum_worst);
  if (mass_source_on_) mass_source_ = state_.vapour_source;
  const SolveReport pr = projection_->project(state_, dt, mass_source_on_ ? &mass_source_ : nullptr);
  r.pressure_iterations = pr.iterations;
  r.continuity_error = projection_->continuity_error();
  note_solve("pressure", pr, settings_.pressure.max_iterations, settings_.pressure.relative_tolerance, capped_.pressure,
             capped_.pressure_worst);

  // boundary mass flows of this step
  for (int d = 0; d < 3; ++d) {
    if (grid_.periodic(d)) continue;
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> c{};
      c[d] = side == 0 ? 0 : l.n[d];
      for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
        for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1]) {
          const double F = state_.flux[d][static_cast<std::size_t>(l.at(c[0], c[1], c[2]))] * (side == 0 ? 1.0 : -1.0);
          if (F > 0.0) r.mass.in += F * dt;
          else r.mass.out -= F * dt;
        }
    }
  }
  if (mass_source_on_)
    for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) {
      if (!grid_.is_solid(p)) r.mass.source += mass_source_[static_cast<std::size_t>(p)] * V * dt;
    });

  const double cp = gas_->heat_capacity();
  if (settings_.energy) {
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
  if (settings_.vapour) {
    set_vapour_diffusion(planes);
    const ScalarLedger v =
        scalars_->advance(state_, {ScalarEquation::Quantity::vapour, &state_.Y, &gamma_, &state_.vapour_source, 0.0}, dt);
    r.vapour = {v.in, v.out, v.wall, v.source, 0.0};
    r.scalar_substeps = std::max(r.scalar_substeps, v.substeps);
  }
  if (settings_.energy) add_latent_heat_to_energy_books(r, dt);
  time_ += dt;
  const StepRecord stored = storage();
  r.time_s = time_;
  r.mass.stored = stored.mass.stored;
  r.energy.stored = stored.energy.stored;
  r.vapour.stored = stored.vapour.stored;
  check_state(r);
  for (auto [tot, add] : {std::pair{&totals_.mass, &r.mass}, std::pair{&totals_.energy, &r.energy},
                          std::pair{&totals_.vapour, &r.vapour}}) {
    tot->in += add->in;
    tot->out += add->out;
    tot->wall += add->wall;
    tot->source += add->source;
    tot->stored = add->stored;
  }
  totals_.time_s = time_;
  totals_.dt_s += dt;
  totals_.courant = std::max(totals_.courant, r.courant);
  last_ = r;
  if (observer_) observer_(r);
}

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
    spdlog::warn("fluid: the gas reaches Mach {:.2f} ({:.4g} m/s at {:.4g} K) at {} at t = {:.6g} s; the solver takes "
                 "the gas as incompressible (constant density), which holds below Mach {}: results there are not "
                 "reliable (warned once per run)",
                 mach, speed, state_.T[static_cast<std::size_t>(mach_cell)], describe_cell(mach_cell), t,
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

// p_ref + the solved pressure + the hydrostatic part of a gas of the reference density, which the
// solved pressure leaves out (momentum.hpp).
double FluidSolver::absolute_pressure(int i, int j, int k, std::size_t p) const {
  std::array<double, 3> g = settings_.gravity_m_s2;
  for (int d = 0; d < 3; ++d)
    if (grid_.periodic(d)) g[d] = 0.0;
  const auto x = grid_.centre(i, j, k);
  double hydro = 0.0;
  for (int e = 0; e < 3; ++e) hydro += gas_->density() * g[e] * (x[e] - grid_.origin()[e]);
  return gas_->pressure() + state_.p[p] + hydro;
}

namespace {

// The record's numbers in one list (pointers to const for a const record).
template <class Record>
auto members(Record& r) {
  std::vector<decltype(&r.time_s)> m{&r.time_s, &r.dt_s, &r.courant, &r.continuity_error};
  for (auto* q : {&r.mass, &r.energy, &r.vapour}) m.insert(m.end(), {&q->in, &q->out, &q->wall, &q->source, &q->stored});
  return m;
}

std::vector<double> record_values(const StepRecord& r) {
  std::vector<double> v;
  for (const double* m : members(r)) v.push_back(*m);
  v.insert(v.end(), {static_cast<double>(r.momentum_iterations), static_cast<double>(r.pressure_iterations),
                     static_cast<double>(r.scalar_substeps)});
  return v;
}

void set_record(StepRecord& r, const std::vector<double>& v) {
  const auto m = members(r);
  for (std::size_t k = 0; k < m.size(); ++k) *m[k] = v[k];
  r.momentum_iterations = static_cast<int>(v[m.size()]);
  r.pressure_iterations = static_cast<int>(v[m.size() + 1]);
  r.scalar_substeps = static_cast<int>(v[m.size() + 2]);
}

}  // namespace

// Every double array carried between steps, with its name in the restart file; Self is FluidSolver
// or const FluidSolver (then the arrays are const).
template <class Self>
auto FluidSolver::restart_arrays(Self& self) {
  auto& s = self.state_;
  std::vector<std::pair<std::string, decltype(&s.p)>> a{
      {"p", &s.p}, {"T", &s.T}, {"Y", &s.Y}, {"eps", &s.eps}, {"eps_old", &s.eps_old}, {"rho", &s.rho}, {"mu", &s.mu},
      {"mu_eff", &s.mu_eff}, {"conductivity", &s.conductivity}, {"diffusivity", &s.diffusivity}, {"beta", &s.beta},
      {"heat_source", &s.heat_source}, {"vapour_source", &s.vapour_source},
      {"vapour_enthalpy_source", &s.vapour_enthalpy_source}, {"eps_window_start", &self.eps_window_start_},
      {"eps_window_end", &self.eps_window_end_}, {"gamma", &self.gamma_}, {"scalar_source", &self.scalar_source_},
      {"mass_source", &self.mass_source_}};
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    a.emplace_back(fmt::format("u{}", d), &s.u[i]);
    a.emplace_back(fmt::format("flux{}", d), &s.flux[i]);
    a.emplace_back(fmt::format("drag_explicit{}", d), &s.drag_explicit[i]);
    a.emplace_back(fmt::format("u_old{}", d), &self.u_old_[i]);
  }
  return a;
}

restart::Arrays FluidSolver::restart_state() const {
  restart::Arrays out;
  for (const auto& [name, v] : restart_arrays(*this)) out[name] = *v;
  for (int d = 0; d < 3; ++d) {
    const auto& f = state_.face[static_cast<std::size_t>(d)];
    auto& kinds = out[fmt::format("face{}", d)];
    for (const FaceKind k : f) kinds.push_back(static_cast<double>(k));
  }
  out["last_step"] = record_values(last_);
  out["totals"] = record_values(totals_);
  out["initial"] = record_values(initial_);
  out["scalars"] = {time_, last_dt_, settings_.vapour ? 1.0 : 0.0, mass_source_on_ ? 1.0 : 0.0};
  return out;
}

void FluidSolver::restore(const restart::Arrays& saved) {
  const auto& scalars = restart::take(saved, "scalars", 4);
  time_ = scalars[0];
  last_dt_ = scalars[1];
  settings_.vapour = scalars[2] != 0.0;
  mass_source_on_ = scalars[3] != 0.0;
  const std::size_t size = grid_.layout().size;
  for (const auto& [name, v] : restart_arrays(*this)) {  // empty: an array the run does not use (no vapour)
    const auto it = saved.find(name);
    *v = restart::take(saved, name, it != saved.end() && it->second.empty() ? 0 : size);
  }
  for (int d = 0; d < 3; ++d) {
    auto& f = state_.face[static_cast<std::size_t>(d)];
    const auto& kinds = restart::take(saved, fmt::format("face{}", d), size);
    for (std::size_t k = 0; k < size; ++k) f[k] = static_cast<FaceKind>(static_cast<int>(kinds[k]));
  }
  const std::size_t record = record_values(last_).size();
  set_record(last_, restart::take(saved, "last_step", record));
  set_record(totals_, restart::take(saved, "totals", record));
  set_record(initial_, restart::take(saved, "initial", record));
  bc_.apply_schedules(time_);  // the inlet velocities of the last step, which the next time step is chosen with
}

GasFields FluidSolver::gas_fields() const {
  using F = bridge::FieldId;
  const auto& l = grid_.layout();
  const std::size_t n = l.cells();
  const double p0 = gas_->pressure();
  const double rho_ref = gas_->density();
  std::array<double, 3> g = settings_.gravity_m_s2;  // the hydrostatic part taken out of state_.p
  for (int d = 0; d < 3; ++d)
    if (grid_.periodic(d)) g[d] = 0.0;
  for (const auto f : GasFields::ids()) out_[f].resize(bridge::catalogue_entry(f).components * n);
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t pp) {
    const auto p = static_cast<std::size_t>(pp);
    const std::size_t c = l.compact(i, j, k);
    const std::array<int, 3> ci{i, j, k};
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      out_[F::gas_velocity][3 * c + static_cast<std::size_t>(d)] = 0.5 * (state_.u[d][p] + state_.u[d][p + sd]);
      // pressure gradient from the faces that carry a pressure difference
      const double h = grid_.h()[d];
      double sum = 0.0;
      int count = 0;
      for (int side = 0; side < 2; ++side) {
        const std::size_t f = side == 0 ? p : p + sd;
        const auto kind = state_.face[d][f];
        if (kind == FaceKind::unknown) {
          sum += side == 0 ? (state_.p[p] - state_.p[p - sd]) / h : (state_.p[p + sd] - state_.p[p]) / h;
          ++count;
        } else if (kind == FaceKind::outlet) {
          std::array<int, 3> cc = ci;
          const auto& patch = bc_.at(2 * d + side, cc[0], cc[1], cc[2]);
          const double pb = patch.pressure_Pa - p0;  // on the same hydrostatic basis as state_.p
          sum += side == 0 ? (state_.p[p] - pb) / (0.5 * h) : (pb - state_.p[p]) / (0.5 * h);
          ++count;
        }
      }
      out_[F::gas_pressure_gradient][3 * c + static_cast<std::size_t>(d)] = (count > 0 ? sum / count : 0.0) + rho_ref * g[d];
    }
    out_[F::gas_temperature][c] = state_.T[p];
    out_[F::vapour_mass_fraction][c] = state_.Y[p];
    out_[F::gas_density][c] = state_.rho[p];
    out_[F::gas_viscosity][c] = state_.mu[p];
    out_[F::gas_pressure][c] = absolute_pressure(i, j, k, p);
  });
  GasFields views;
  for (const auto f : GasFields::ids()) views[f] = out_[f];
  return views;
}

}  // namespace kiln::fluid
