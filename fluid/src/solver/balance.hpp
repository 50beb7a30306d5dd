#pragma once
// The conservation ledger of the gas: per step, what came in and went out through the boundaries,
// what the sources added, and what is stored at the end. Energy is the mixture enthalpy
// c_p (T - T_ref) + Y L(T_ref) with T_ref = 298.15 K (kiln::constants::enthalpy_reference_temperature):
// sensible heat plus the latent heat the vapour carries, the reference of the particles' vapour
// enthalpy (liquid water at T_ref). Without the vapour equation, the sensible part only.
#include <array>
#include <string_view>
#include <vector>

#include "kiln/units/constants.hpp"

namespace kiln::fluid {

inline constexpr double T_ref = constants::enthalpy_reference_temperature;

// The particles send the vapour's enthalpy relative to liquid water at T_ref (bridge/PROTOCOL.md
// section 5: c_l (T_p - T_ref) + L(T_p)), so it holds the latent heat. The gas keeps that latent
// heat with its vapour, not in its temperature: the mixture enthalpy is c_p (T - T_ref) + Y L(T_ref)
// (Bird, Stewart & Lightfoot, Transport Phenomena, 2nd ed., eq. 19.3-4 with the enthalpy of each
// species from a common reference), and the vapour equation carries the Y L(T_ref) part. The energy
// equation, whose variable is the sensible part, therefore takes vapour_enthalpy_source minus
// L(T_ref) vapour_source: only what the vapour brings above its own latent heat at T_ref.
[[nodiscard]] double latent_heat_at_reference();

struct QuantityBalance {
  double in = 0.0;      // through inlets and outlet backflow, including diffusion at inlets
  double out = 0.0;     // through outlets
  double wall = 0.0;    // conduction through fixed-temperature walls (energy only)
  double source = 0.0;  // integrated volume sources
  double stored = 0.0;  // held by the gas at the end of the step
  /// Stored change that the fluxes and sources do not explain (0 up to rounding and solver tolerance).
  [[nodiscard]] double imbalance(double stored_before) const { return stored - stored_before - (in - out + wall + source); }
};

struct StepRecord {
  double time_s = 0.0;  // at the end of the step
  double dt_s = 0.0;
  double courant = 0.0;
  int momentum_iterations = 0;
  int pressure_iterations = 0;
  int scalar_substeps = 0;
  double continuity_error = 0.0;  // max |div residual| dt / cell mass
  QuantityBalance mass;    // kg
  QuantityBalance energy;  // J
  QuantityBalance vapour;  // kg
};

/// Appends the books of mass, energy and vapour in the order of the ledgers' columns: in, out,
/// wall (energy only), source, stored, and the imbalance against `before`'s storage.
void append_books(std::vector<double>& row, const StepRecord& r, const StepRecord& before);

/// Column names of the balance CSV, in the order of balance_row().
inline constexpr std::array<std::string_view, 23> balance_columns{
    "time_s", "dt_s", "courant", "momentum_iterations", "pressure_iterations", "scalar_substeps",
    "continuity_error", "mass_in_kg", "mass_out_kg", "mass_source_kg", "mass_stored_kg", "mass_imbalance_kg",
    "energy_in_J", "energy_out_J", "energy_wall_J", "energy_source_J", "energy_stored_J", "energy_imbalance_J",
    "vapour_in_kg", "vapour_out_kg", "vapour_source_kg", "vapour_stored_kg", "vapour_imbalance_kg"};

}  // namespace kiln::fluid
