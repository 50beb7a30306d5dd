#include "coupling/exchange.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "kiln/bridge/fields.hpp"

namespace kiln::fluid::coupling {

namespace {
using enum bridge::FieldId;
constexpr auto optional = bridge::Need::optional;

// The fields each equation takes from the particles. Continuity and momentum are always solved.
bridge::FieldUse continuity_fields() { return {.reads = {{solid_volume_fraction}}}; }
bridge::FieldUse momentum_fields() { return {.reads = {{drag_coefficient, optional}, {drag_momentum_explicit, optional}}}; }
// the energy equation needs vapour_source too: it takes the latent heat out of vapour_enthalpy_source
bridge::FieldUse energy_fields() {
  return {.reads = {{heat_source, optional}, {vapour_source, optional}, {vapour_enthalpy_source, optional}}};
}
bridge::FieldUse vapour_fields() { return {.reads = {{vapour_source, optional}}}; }

bridge::FieldUse every_gas_field() {
  bridge::FieldUse use;
  for (const auto f : GasFields::ids()) use.writes.push_back(f);
  return use;
}
}  // namespace

bridge::FieldOffer fluid_offer(const FluidSettings& s) {
  auto use = every_gas_field();
  use += continuity_fields();
  use += momentum_fields();
  if (s.energy) use += energy_fields();
  if (s.vapour) use += vapour_fields();
  return bridge::field_offer(use);
}

bridge::CartesianBlock announced_cells(const CartesianBlock& b) {
  bridge::CartesianBlock c;
  c.origin = b.origin_m;
  c.spacing = b.spacing_m;
  for (int d = 0; d < 3; ++d) c.counts[static_cast<std::size_t>(d)] = static_cast<std::uint64_t>(b.counts[static_cast<std::size_t>(d)]);
  c.solid = b.solid;
  return c;
}

void write_gas_fields(const FluidSolver& solver, bridge::Outbox& out) {
  const GasFields gas = solver.gas_fields();
  for (const auto& spec : out.fields()) {
    const auto values = gas.field(spec.name);
    if (values.empty()) throw FluidError(fmt::format("the controller asked for '{}', which kiln-fluid does not compute", spec.name));
    out.set(spec.name, values);
  }
}

SourceTotals& SourceTotals::operator+=(const SourceTotals& o) {
  volume_time_m3s += o.volume_time_m3s;
  heat_J += o.heat_J;
  vapour_kg += o.vapour_kg;
  vapour_enthalpy_J += o.vapour_enthalpy_J;
  return *this;
}

ReceivedSources apply_sources(FluidSolver& solver, const bridge::Fields& sources, double dT, bool first) {
  const auto s = sources.views<ParticleSources>();
  if (first) solver.set_initial_solid_fraction(s[solid_volume_fraction]);
  solver.set_particle_sources(s);

  ReceivedSources r;
  const auto& block = solver.cells();
  const double V = block.spacing_m[0] * block.spacing_m[1] * block.spacing_m[2];
  auto book = [&](std::span<const double> v, double SourceTotals::*term) {
    if (v.empty()) return;  // size checked by set_particle_sources
    for (std::size_t c = 0; c < v.size(); ++c) {
      const double amount = v[c] * V * dT;
      r.all.*term += amount;
      if (block.solid[c]) r.solid_cells.*term += amount;
    }
  };
  book(s[solid_volume_fraction], &SourceTotals::volume_time_m3s);
  book(s[heat_source], &SourceTotals::heat_J);
  book(s[vapour_source], &SourceTotals::vapour_kg);
  book(s[vapour_enthalpy_source], &SourceTotals::vapour_enthalpy_J);
  return r;
}

}  // namespace kiln::fluid::coupling
