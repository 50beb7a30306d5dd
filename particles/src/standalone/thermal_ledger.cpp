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

double Book::exchanged() const {
  double sum = 0;
  for (const auto& t : terms) sum += t.value;
  return sum;
}

double Book::relative_residual() const { return relative(change, exchanged(), scale); }

std::string Book::leak(double tolerance) const {
  const double r = relative_residual();
  if (!(r > tolerance) && std::isfinite(r)) return "";
  std::string sum;
  for (const auto& t : terms)
    sum += fmt::format("{}{} {:.12g} {}", sum.empty() ? (t.value < 0 ? "- " : "") : (t.value < 0 ? " - " : " + "),
                       t.name, std::abs(t.value), unit);
  if (terms.size() > 1) sum += fmt::format(" = {:.12g} {}", exchanged(), unit);
  return fmt::format("{} leaks: {} {:.12g} {}, but {} (relative residual {:.2e} of {:.6g} {} > {:.0e})", name,
                     change_name, change, unit, sum, r, scale, unit, tolerance);
}

std::string leaks(std::span<const Book> books, double tolerance) {
  std::string out;
  for (const auto& b : books)
    if (const auto s = b.leak(tolerance); !s.empty()) out += (out.empty() ? "" : "; ") + s;
  return out;
}

ThermalLedger::ThermalLedger(const ThermalCore& core)
    : initial_enthalpy_J_(total_enthalpy(core)), initial_water_kg_(total_water(core)) {}

void ThermalLedger::add_window(const ThermalCore& core, double contact_heat_gross_J) {
  const auto& e = core.exchange();
  for (std::size_t i = 0; i < e.heat_from_gas_J.size(); ++i) {
    heat_from_gas_J_ += e.heat_from_gas_J[i];
    external_heat_J_ += e.external_heat_J[i];
  }
  for (std::size_t i = 0; i < e.vapour_released_kg.size(); ++i) {
    vapour_released_kg_ += e.vapour_released_kg[i];
    vapour_enthalpy_J_ += e.vapour_enthalpy_J[i];
  }
  contact_heat_gross_J_ += contact_heat_gross_J;
}

void ThermalLedger::record_removal(const ThermalCore& core, std::size_t i, double pending_heat_J) {
  removed_enthalpy_J_ += core.enthalpy_J(i) + pending_heat_J;
  external_heat_J_ += pending_heat_J;
  if (core.has_drying()) removed_water_kg_ += core.moisture_kg()[i];
}

void ThermalLedger::record_insertion(const ThermalCore& core, std::size_t i) {
  initial_enthalpy_J_ += core.enthalpy_J(i);
  if (core.has_drying()) initial_water_kg_ += core.moisture_kg()[i];
}

std::vector<double> ThermalLedger::saved() const {
  return {initial_enthalpy_J_, initial_water_kg_, removed_enthalpy_J_, removed_water_kg_, heat_from_gas_J_,
          external_heat_J_,    vapour_enthalpy_J_, vapour_released_kg_, contact_heat_gross_J_};
}

void ThermalLedger::restore(std::span<const double> t) {
  double* totals[] = {&initial_enthalpy_J_, &initial_water_kg_,  &removed_enthalpy_J_, &removed_water_kg_,
                      &heat_from_gas_J_,    &external_heat_J_,   &vapour_enthalpy_J_,  &vapour_released_kg_,
                      &contact_heat_gross_J_};
  for (std::size_t k = 0; k < std::size(totals) && k < t.size(); ++k) *totals[k] = t[k];
}

LedgerClosure ThermalLedger::close(const ThermalCore& core, std::optional<double> walls_gave_J) const {
  LedgerClosure c;
  c.energy_change_J = total_enthalpy(core) + removed_enthalpy_J_ - initial_enthalpy_J_;
  c.energy_exchanged_J = heat_from_gas_J_ + external_heat_J_ - vapour_enthalpy_J_;
  c.water_change_kg = initial_water_kg_ - total_water(core) - removed_water_kg_;
  c.water_evaporated_kg = vapour_released_kg_;
  Book energy{"particle energy", "J", "enthalpy change", c.energy_change_J,
              {{"heat from gas", heat_from_gas_J_}, {"contact and wall heat", external_heat_J_},
               {"vapour enthalpy", -vapour_enthalpy_J_}}};
  energy.scale = std::abs(c.energy_change_J) + std::abs(heat_from_gas_J_) + std::abs(external_heat_J_) +
                 std::abs(vapour_enthalpy_J_);
  Book water{"particle water", "kg", "water lost", c.water_change_kg, {{"vapour released", vapour_released_kg_}}};
  water.scale = std::max(std::abs(c.water_change_kg), std::abs(vapour_released_kg_));
  c.books = {energy, water};
  if (walls_gave_J) {
    Book walls{"wall heat", "J", "contact and wall heat the particles received", external_heat_J_,
               {{"heat the walls gave", *walls_gave_J}}};
    walls.scale = std::abs(external_heat_J_) + std::abs(*walls_gave_J) + contact_heat_gross_J_;
    c.books.push_back(walls);
  }
  return c;
}

double LedgerClosure::energy_relative_residual() const { return books[0].relative_residual(); }
double LedgerClosure::water_relative_residual() const { return books[1].relative_residual(); }
std::string LedgerClosure::verdict(double tolerance) const { return leaks(books, tolerance); }

}  // namespace kiln::particles
