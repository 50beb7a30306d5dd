#include "standalone/thermal_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace kiln::particles {

namespace {

double total_enthalpy(const ThermalCore& core) {
  double h = 0;
  for (std::size_t i = 0; i < core.size(); ++i) h += core.enthalpy_J(i);
  return h;
}

double total_water(const ThermalCore& core) {
  double m = 0;
  for (double x : core.moisture_kg()) m += x;
  return m;
}

double relative(double a, double b, double scale) { return std::abs(a - b) / std::max(scale, 1e-300); }

}  // namespace

ThermalLedger::ThermalLedger(const ThermalCore& core)
    : initial_enthalpy_J_(total_enthalpy(core)), initial_water_kg_(total_water(core)) {}

void ThermalLedger::add_window(const ThermalCore& core) {
  const auto& e = core.exchange();
  for (std::size_t i = 0; i < e.heat_from_gas_J.size(); ++i) {
    heat_from_gas_J_ += e.heat_from_gas_J[i];
    external_heat_J_ += e.external_heat_J[i];
  }
  for (std::size_t i = 0; i < e.vapour_released_kg.size(); ++i) {
    vapour_released_kg_ += e.vapour_released_kg[i];
    vapour_enthalpy_J_ += e.vapour_enthalpy_J[i];
  }
}

void ThermalLedger::record_removal(const ThermalCore& core, std::size_t i) {
  removed_enthalpy_J_ += core.enthalpy_J(i);
  if (core.has_drying()) removed_water_kg_ += core.moisture_kg()[i];
}

void ThermalLedger::record_insertion(const ThermalCore& core, std::size_t i) {
  initial_enthalpy_J_ += core.enthalpy_J(i);
  if (core.has_drying()) initial_water_kg_ += core.moisture_kg()[i];
}

std::vector<double> ThermalLedger::saved() const {
  return {initial_enthalpy_J_, initial_water_kg_, removed_enthalpy_J_, removed_water_kg_,
          heat_from_gas_J_,    external_heat_J_,  vapour_enthalpy_J_,  vapour_released_kg_};
}

void ThermalLedger::restore(std::span<const double> t) {
  double* totals[] = {&initial_enthalpy_J_, &initial_water_kg_, &removed_enthalpy_J_, &removed_water_kg_,
                      &heat_from_gas_J_,    &external_heat_J_,  &vapour_enthalpy_J_,  &vapour_released_kg_};
  for (std::size_t k = 0; k < std::size(totals) && k < t.size(); ++k) *totals[k] = t[k];
}

LedgerClosure ThermalLedger::close(const ThermalCore& core) const {
  LedgerClosure c;
  c.energy_change_J = total_enthalpy(core) + removed_enthalpy_J_ - initial_enthalpy_J_;
  c.energy_exchanged_J = heat_from_gas_J_ + external_heat_J_ - vapour_enthalpy_J_;
  c.water_change_kg = initial_water_kg_ - total_water(core) - removed_water_kg_;
  c.water_evaporated_kg = vapour_released_kg_;
  c.energy_scale_J = std::abs(c.energy_change_J) + std::abs(heat_from_gas_J_) + std::abs(external_heat_J_) +
                     std::abs(vapour_enthalpy_J_);
  return c;
}

double LedgerClosure::energy_relative_residual() const {
  return relative(energy_change_J, energy_exchanged_J, energy_scale_J);
}

double LedgerClosure::water_relative_residual() const {
  if (water_change_kg == 0 && water_evaporated_kg == 0) return 0;
  return relative(water_change_kg, water_evaporated_kg, std::max(std::abs(water_change_kg), std::abs(water_evaporated_kg)));
}

std::string LedgerClosure::verdict(double tolerance) const {
  std::string out;
  if (energy_relative_residual() > tolerance)
    out += fmt::format("energy leaks: particle enthalpy changed by {:.12g} J but the exchanges add up to {:.12g} J "
                       "(relative residual {:.2e} > {:.0e}); ",
                       energy_change_J, energy_exchanged_J, energy_relative_residual(), tolerance);
  if (water_relative_residual() > tolerance)
    out += fmt::format("water leaks: particles lost {:.12g} kg but {:.12g} kg evaporated (relative residual {:.2e} > {:.0e})",
                       water_change_kg, water_evaporated_kg, water_relative_residual(), tolerance);
  return out;
}

}  // namespace kiln::particles
