#pragma once
// Which canonical fields (PROTOCOL.md section 5) the particle side offers, derived from the models
// a scene builds, and the window-average sources written into the bridge's outbox.
#include <functional>
#include <string_view>

#include "coupling/window_coupling.hpp"
#include "kiln/bridge/data.hpp"
#include "kiln/bridge/settings.hpp"

namespace kiln::particles::coupling {

/// The particles' volume in the cells: solid_volume_fraction, written by every coupled run.
[[nodiscard]] bridge::FieldUse particle_volume_fields();

/// The offer of a coupled run: the particles' volume, then the fields of each model it built, in
/// this order: the drag law (DragLaw::exchanged_fields), the pressure-gradient force
/// (DragOptions::exchanged_fields), the thermal models (ThermalModels::exchanged_fields).
[[nodiscard]] bridge::FieldOffer particle_offer(const DragOptions& drag, const bridge::FieldUse& thermal);

/// Views of the received gas fields (empty spans for fields not exchanged).
[[nodiscard]] GasOnCells gas_on_cells(const bridge::Fields& gas);

/// What the cells received, reconstructed from the values sent: sum_c field_c V_c dT.
struct SentTotals {
  double volume_time = 0;  // m3 s
  Vec3 momentum_to_gas;    // N s: sum_c V_c dT (drag_momentum_explicit - drag_coefficient u_g)
  double heat_J = 0, vapour_kg = 0, vapour_enthalpy_J = 0;
};

/// Where a source field goes: its writable values, or an empty span when it is not exchanged.
using SourceSink = std::function<std::span<double>(bridge::FieldId field)>;

/// Fills every source field the sink takes (solid_volume_fraction, drag_coefficient,
/// drag_momentum_explicit, heat_source, vapour_source, vapour_enthalpy_source) from the window's sums
/// as averages over dT per total cell volume; `gas_velocity` (3 per cell, may be empty) is the
/// window's gas velocity, for the momentum the gas received.
SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> gas_velocity, const SourceSink& sink);
/// The same into the bridge's outbox.
SentTotals write_sources(const WindowCoupling& wc, double dT, std::span<const double> gas_velocity, bridge::Outbox& out);

}  // namespace kiln::particles::coupling
