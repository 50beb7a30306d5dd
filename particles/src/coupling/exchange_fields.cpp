#include "coupling/exchange_fields.hpp"

#include <algorithm>

namespace kiln::particles::coupling {

bridge::FieldOffer particle_offer(const ModelNeeds& n) {
  bridge::FieldOffer offer;
  auto write = [&](std::string_view name) { offer.writes.push_back(bridge::catalogue_field(name)); };
  auto read = [&](std::string_view name, bridge::Need need = bridge::Need::required) {
    offer.reads.push_back({bridge::catalogue_field(name), need});
  };
  write("solid_volume_fraction");
  if (n.drag) write("drag_coefficient"), write("drag_momentum_explicit");
  if (n.gas_heat) write("heat_source");
  if (n.drying) write("vapour_source"), write("vapour_enthalpy_source");
  if (n.drag || n.gas_heat || n.drying) read("gas_velocity");
  if (n.drag) read("gas_density"), read("gas_viscosity");
  if (n.drag && n.pressure_force) read("gas_pressure_gradient");
  if (n.gas_heat || n.drying) read("gas_temperature"), read("gas_pressure", bridge::Need::optional);
  if (n.drying) read("vapour_mass_fraction");
  return offer;
}

GasOnCells gas_on_cells(const bridge::Fields& gas) {
  auto view = [&](std::string_view name) { return gas.has(name) ? gas[name].values() : std::span<const double>{}; };
  return {view("gas_velocity"), view("gas_pressure_gradient"), view("gas_temperature"), view("vapour_mass_fraction"),
          view("gas_density"),  view("gas_viscosity"),         view("gas_pressure")};
}

SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> u, bridge::Outbox& out) {
  return write_sources(wc, dT, u, [&](std::string_view name) { return out.has(name) ? out[name] : std::span<double>{}; });
}

SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> u, const SourceSink& sink) {
  const auto& cells = wc.cells();
  const auto& s = wc.sums();
  const std::size_t nc = cells.cells();
  SentTotals sent;
  // value = sum / (V_c dT); what the cell gets back is value V_c dT.
  auto put = [&](std::string_view name, const std::vector<double>& sum, std::size_t comps, double* total) {
    const auto field = sink(name);
    if (field.empty()) return;
    if (sum.empty()) {  // nothing deposited (e.g. no particles yet): the cells receive zero
      std::fill(field.begin(), field.end(), 0.0);
      return;
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const double v = cells.volume(c) * dT;
      for (std::size_t k = 0; k < comps; ++k) {
        field[comps * c + k] = sum[comps * c + k] / v;
        if (total) *total += field[comps * c + k] * v;
      }
    }
  };
  put("solid_volume_fraction", s.volume_time, 1, &sent.volume_time);
  put("heat_source", s.heat_J, 1, &sent.heat_J);
  put("vapour_source", s.vapour_kg, 1, &sent.vapour_kg);
  put("vapour_enthalpy_source", s.vapour_enthalpy_J, 1, &sent.vapour_enthalpy_J);
  put("drag_coefficient", s.beta_time, 1, nullptr);
  put("drag_momentum_explicit", s.beta_u_time, 3, nullptr);
  const auto beta = sink("drag_coefficient");
  const auto explicit_part = sink("drag_momentum_explicit");
  if (!beta.empty() && !explicit_part.empty()) {
    double m[3] = {0, 0, 0};
    for (std::size_t c = 0; c < nc; ++c) {
      const double v = cells.volume(c) * dT;
      for (std::size_t k = 0; k < 3; ++k)
        m[k] += (explicit_part[3 * c + k] - beta[c] * (u.empty() ? 0.0 : u[3 * c + k])) * v;
    }
    sent.momentum_to_gas = {m[0], m[1], m[2]};
  }
  return sent;
}

}  // namespace kiln::particles::coupling
