#include "coupling/exchange_fields.hpp"

#include <algorithm>

namespace kiln::particles::coupling {

using enum bridge::FieldId;

bridge::FieldUse particle_volume_fields() { return {.writes = {solid_volume_fraction}}; }

bridge::FieldOffer particle_offer(const DragOptions& drag, const bridge::FieldUse& thermal) {
  auto use = particle_volume_fields();
  if (drag.law) use += drag.law->exchanged_fields();
  use += drag.exchanged_fields();
  use += thermal;
  return bridge::field_offer(use);
}

GasOnCells gas_on_cells(const bridge::Fields& gas) { return gas.views<GasOnCells>(); }

SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> u, bridge::Outbox& out) {
  return write_sources(wc, dT, u, [&](bridge::FieldId f) { return out.has(f) ? out[f] : std::span<double>{}; });
}

SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> u, const SourceSink& sink) {
  const auto& cells = wc.cells();
  const auto& s = wc.sums();
  const std::size_t nc = cells.cells();
  SentTotals sent;
  // value = sum / (V_c dT); what the cell gets back is value V_c dT.
  auto put = [&](bridge::FieldId id, const std::vector<double>& sum, std::size_t comps, double* total) {
    const auto field = sink(id);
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
  put(solid_volume_fraction, s.volume_time, 1, &sent.volume_time);
  put(heat_source, s.heat_J, 1, &sent.heat_J);
  put(vapour_source, s.vapour_kg, 1, &sent.vapour_kg);
  put(vapour_enthalpy_source, s.vapour_enthalpy_J, 1, &sent.vapour_enthalpy_J);
  put(drag_coefficient, s.beta_time, 1, nullptr);
  put(drag_momentum_explicit, s.beta_u_time, 3, nullptr);
  const auto beta = sink(drag_coefficient);
  const auto explicit_part = sink(drag_momentum_explicit);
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
