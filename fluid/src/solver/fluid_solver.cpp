// FluidSolver's exchange with the particles: the sources it takes (through the bridge or prescribed)
// and the gas fields it gives. The rest of the solver: build_from_scene.cpp (the solver from the
// scene), step_sequence.cpp (advance and the step), properties.cpp, balance_books.cpp,
// state_checks.cpp, restart_state.cpp.
#include "solver/fluid_solver.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "equations/face_kinds.hpp"
#include "grid/ghosts.hpp"
#include "kiln/bridge/fields.hpp"

namespace kiln::fluid {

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
