#pragma once
// The books of the particles' energy and water: what they hold, what they exchanged in each window
// and what left with removed particles. close() compares the change of holdings with the sum of
// the exchanges; the residual is what leaked.
#include <span>
#include <string>
#include <vector>

#include "thermal/thermal_core.hpp"

namespace kiln::particles {

struct LedgerClosure {
  double energy_change_J = 0;         // particle enthalpy now - at start (+ what left)
  double energy_exchanged_J = 0;      // heat from gas + external heat - vapour enthalpy
  double water_change_kg = 0;         // particle water at start - now (- what left)
  double water_evaporated_kg = 0;     // sum of the windows' vapour released
  double energy_scale_J = 0;          // |change| + |each exchanged term|: what "relative" refers to
  [[nodiscard]] double energy_relative_residual() const;
  [[nodiscard]] double water_relative_residual() const;
  /// "" when both close to `tolerance`, else which term leaks and by how much.
  [[nodiscard]] std::string verdict(double tolerance) const;
};

class ThermalLedger {
 public:
  explicit ThermalLedger(const ThermalCore& core);
  void add_window(const ThermalCore& core);
  /// Books particle i before it is removed (outlets): its enthalpy and water leave the particles.
  void record_removal(const ThermalCore& core, std::size_t i);
  /// Books particle i just appended (inlets): its enthalpy and water join the particles' holdings.
  void record_insertion(const ThermalCore& core, std::size_t i);
  [[nodiscard]] LedgerClosure close(const ThermalCore& core) const;

  [[nodiscard]] double heat_from_gas_J() const noexcept { return heat_from_gas_J_; }
  [[nodiscard]] double external_heat_J() const noexcept { return external_heat_J_; }
  [[nodiscard]] double vapour_enthalpy_J() const noexcept { return vapour_enthalpy_J_; }
  [[nodiscard]] double vapour_released_kg() const noexcept { return vapour_released_kg_; }
  /// Every total, for restart files (restore takes what saved gave).
  [[nodiscard]] std::vector<double> saved() const;
  void restore(std::span<const double> totals);

 private:
  double initial_enthalpy_J_ = 0, initial_water_kg_ = 0;
  double removed_enthalpy_J_ = 0, removed_water_kg_ = 0;
  double heat_from_gas_J_ = 0, external_heat_J_ = 0, vapour_enthalpy_J_ = 0, vapour_released_kg_ = 0;
};

}  // namespace kiln::particles
