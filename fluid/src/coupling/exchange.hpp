#pragma once
// What kiln-fluid exchanges through the bridge (bridge/PROTOCOL.md section 5): its field offer,
// derived from the equations the scene solves; its cells as the bridge announces them; the gas
// fields of a window; and the particle sources, applied to the solver and booked as the particle
// side books what it sent (value x cell volume x dT, summed over cells).
#include "kiln/bridge/cells.hpp"
#include "kiln/bridge/data.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid::coupling {

/// Writes every gas field it has (the negotiation keeps those the particle side reads). Reads
/// solid_volume_fraction (required) and, optional: drag_coefficient and drag_momentum_explicit;
/// heat_source and vapour_enthalpy_source when it solves the gas energy; vapour_source when it
/// solves the vapour. A source this fluid does not read is not exchanged (a heat-only scene sends no
/// vapour field; [fluid] energy = false reads no heat).
[[nodiscard]] bridge::FieldOffer fluid_offer(const FluidSettings& settings);

/// The block and its solid mask in the bridge's terms (same cell order, x fastest).
[[nodiscard]] bridge::CartesianBlock announced_cells(const CartesianBlock& block);

/// Fills every negotiated field of `out` with the solver's gas at its current time.
void write_gas_fields(const FluidSolver& solver, bridge::Outbox& out);

/// Time-integrated sources of one or more windows: sum over cells of value x V_cell x dT.
struct SourceTotals {
  double volume_time_m3s = 0.0;   // solid volume x time
  double heat_J = 0.0;            // heat_source
  double vapour_kg = 0.0;         // vapour_source
  double vapour_enthalpy_J = 0.0;  // vapour_enthalpy_source
  SourceTotals& operator+=(const SourceTotals& o);
};

struct ReceivedSources {
  SourceTotals all;          // every cell, as the particle side counts what it sent
  SourceTotals solid_cells;  // the part that fell into solid cells (no gas there: not applied)
};

/// Hands the window's sources to the solver (absent fields are zero). In the first window
/// (`first`) the solid fraction is also the initial one: the particles were there at t = 0.
ReceivedSources apply_sources(FluidSolver& solver, const bridge::Fields& sources, double dT, bool first);

}  // namespace kiln::fluid::coupling
