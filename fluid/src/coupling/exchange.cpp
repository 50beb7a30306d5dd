#include "coupling/exchange.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "kiln/bridge/fields.hpp"

namespace kiln::fluid::coupling {

bridge::FieldOffer fluid_offer(const FluidSettings& s) {
  bridge::FieldOffer offer;
  for (const auto& f : gas_field_infos) offer.writes.push_back(bridge::catalogue_field(f.name));
  auto read = [&](std::string_view name, bridge::Need need) { offer.reads.push_back({bridge::catalogue_field(name), need}); };
  read("solid_volume_fraction", bridge::Need::required);
  read("drag_coefficient", bridge::Need::optional);
  read("drag_momentum_explicit", bridge::Need::optional);
  if (s.energy) read("heat_source", bridge::Need::optional);
  // the energy equation needs it too: it takes the latent heat out of vapour_enthalpy_source
  if (s.vapour || s.energy) read("vapour_source", bridge::Need::optional);
  if (s.energy) read("vapour_enthalpy_source", bridge::Need::optional);
  return offer;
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
  auto view = [&](std::string_view name) {
    return sources.has(name) ? sources[name].values() : std::span<const double>{};
  };
  const ParticleSources s{view("solid_volume_fraction"), view("drag_coefficient"), view("drag_momentum_explicit"),
                          view("heat_source"),           view("vapour_source"),    view("vapour_enthalpy_source")};
  if (first) solver.set_initial_solid_fraction(s.solid_volume_fraction);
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
  book(s.solid_volume_fraction, &SourceTotals::volume_time_m3s);
  book(s.heat_source, &SourceTotals::heat_J);
  book(s.vapour_source, &SourceTotals::vapour_kg);
  book(s.vapour_enthalpy_source, &SourceTotals::vapour_enthalpy_J);
  return r;
}

}  // namespace kiln::fluid::coupling
