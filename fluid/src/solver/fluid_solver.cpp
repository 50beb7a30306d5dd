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

std::span<const double> GasFields::field(std::string_view name) const {
  const std::span<const double> all[] = {gas_velocity, gas_pressure_gradient, gas_temperature, vapour_mass_fraction,
                                         gas_density, gas_viscosity, gas_pressure};
  for (std::size_t i = 0; i < gas_field_infos.size(); ++i)
    if (gas_field_infos[i].name == name) return all[i];
  return {};
}

void FluidSolver::set_particle_source(std::string_view name, std::span<const double> values) {
  const auto& l = grid_.layout();
  const std::size_t n = l.cells();
  const auto it = std::ranges::find(particle_source_fields, name, &FieldInfo::name);
  if (it == particle_source_fields.end())
    throw FluidError(fmt::format("unknown particle source field '{}'", name));
  const auto comps = static_cast<std::size_t>(it->components);
  if (!values.empty() && values.size() != n * comps)
    throw FluidError(fmt::format("particle source '{}' has {} values; the fluid has {} cells x {} components", name,
                                 values.size(), n, comps));
  check_source_values(name, values, comps);
  auto scatter = [&](std::vector<double>& dst, std::size_t comp) {
    for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
      dst[static_cast<std::size_t>(p)] = values.empty() ? 0.0 : values[comps * l.compact(i, j, k) + comp];
    });
  };
  if (name == "solid_volume_fraction") {
    if (values.empty()) return;  // unchanged
    for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t p) {
      eps_window_end_[static_cast<std::size_t>(p)] = 1.0 - values[l.compact(i, j, k)];
    });
    fill_ghosts(l, bc_.periodic_directions(), eps_window_end_, GhostRule::copy_nearest);
  } else if (name == "drag_coefficient") {
    scatter(state_.beta, 0);
  } else if (name == "drag_momentum_explicit") {
    for (std::size_t c = 0; c < 3; ++c) scatter(state_.drag_explicit[c], c);
  } else if (name == "heat_source") {
    scatter(state_.heat_source, 0);
  } else if (name == "vapour_source") {
    // The vapour equation needs it, and the energy equation its latent heat (latent_heat_at_reference).
    if (!settings_.vapour && !(settings_.energy && !values.empty())) return;
    if (state_.vapour_source.empty()) state_.vapour_source.assign(l.size, 0.0);
    scatter(state_.vapour_source, 0);
  } else {
    scatter(state_.vapour_enthalpy_source, 0);
  }
}

// Every source a run takes (from the particles through the bridge, or prescribed in the scene or a
// file) is checked against the range of its field in the bridge catalogue (PROTOCOL.md section 5),
// so that both paths refuse the same values with the same words.
void FluidSolver::check_source_values(std::string_view name, std::span<const double> values, std::size_t comps) const {
  const auto bad = bridge::first_value_outside(values, bridge::value_range(name));
  if (!bad) return;
  const auto& l = grid_.layout();
  const std::size_t c = *bad / comps;
  const int i = static_cast<int>(c % static_cast<std::size_t>(l.n[0]));
  const int j = static_cast<int>(c / static_cast<std::size_t>(l.n[0]) % static_cast<std::size_t>(l.n[1]));
  const int k = static_cast<int>(c / (static_cast<std::size_t>(l.n[0]) * static_cast<std::size_t>(l.n[1])));
  const auto unit = bridge::catalogue_field(name).unit;
  throw FluidError(fmt::format("particle source {}{} = {} at cell {} ({}, {}, {}), which must be {}{}", name,
                               comps == 3 ? fmt::format("[{}]", "xyz"[*bad % 3]) : std::string(), values[*bad], c, i, j,
                               k, bridge::value_range(name).describe(unit),
                               name == "solid_volume_fraction" ? ": the gas needs a volume fraction above 0" : ""));
}

void FluidSolver::set_particle_sources(const ParticleSources& s) {
  set_particle_source("solid_volume_fraction", s.solid_volume_fraction);
  set_particle_source("drag_coefficient", s.drag_coefficient);
  set_particle_source("drag_momentum_explicit", s.drag_momentum_explicit);
  set_particle_source("heat_source", s.heat_source);
  set_particle_source("vapour_source", s.vapour_source);
  set_particle_source("vapour_enthalpy_source", s.vapour_enthalpy_source);
  const auto periodic = bc_.periodic_directions();
  for (auto* v : {&state_.beta, &state_.heat_source, &state_.vapour_source, &state_.vapour_enthalpy_source})
    if (!v->empty()) fill_ghosts(grid_.layout(), periodic, *v, GhostRule::copy_nearest);
  for (auto& v : state_.drag_explicit) fill_ghosts(grid_.layout(), periodic, v, GhostRule::copy_nearest);
}

void FluidSolver::set_initial_solid_fraction(std::span<const double> phi) {
  if (time_ != 0.0 || totals_.dt_s != 0.0)
    throw FluidError(fmt::format("the initial solid volume fraction can only be set before the first step (fluid time {} s)",
                                 time_));
  set_particle_source("solid_volume_fraction", phi);
  eps_window_start_ = eps_window_end_;
  state_.eps = eps_window_end_;
  state_.eps_old = eps_window_end_;
  state_changed();
}

GasFields FluidSolver::gas_fields() const {
  const auto& l = grid_.layout();
  const std::size_t n = l.cells();
  const double p0 = gas_->pressure();
  const double rho_ref = gas_->density();
  std::array<double, 3> g = settings_.gravity_m_s2;  // the hydrostatic part taken out of state_.p
  for (int d = 0; d < 3; ++d)
    if (grid_.periodic(d)) g[d] = 0.0;
  out_[0].resize(3 * n);
  out_[1].resize(3 * n);
  for (std::size_t f = 2; f < out_.size(); ++f) out_[f].resize(n);
  for_each_cell(l, [&](int i, int j, int k, std::ptrdiff_t pp) {
    const auto p = static_cast<std::size_t>(pp);
    const std::size_t c = l.compact(i, j, k);
    const std::array<int, 3> ci{i, j, k};
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      out_[0][3 * c + static_cast<std::size_t>(d)] = 0.5 * (state_.u[d][p] + state_.u[d][p + sd]);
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
      out_[1][3 * c + static_cast<std::size_t>(d)] = (count > 0 ? sum / count : 0.0) + rho_ref * g[d];
    }
    out_[2][c] = state_.T[p];
    out_[3][c] = state_.Y[p];
    out_[4][c] = state_.rho[p];
    out_[5][c] = state_.mu[p];
    out_[6][c] = absolute_pressure(i, j, k, p);
  });
  return {out_[0], out_[1], out_[2], out_[3], out_[4], out_[5], out_[6]};
}

}  // namespace kiln::fluid
