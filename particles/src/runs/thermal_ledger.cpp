#include "runs/thermal_ledger.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

namespace kiln::particles {

namespace {

// What the particles hold now: sum of H_i and of |H_i| [J], sum of m_i [kg].
struct Holdings {
  CompensatedSum enthalpy_J, enthalpy_magnitude_J, water_kg;
};

Holdings holdings(const ThermalCore& core) {
  Holdings h;
  for (std::size_t i = 0; i < core.size(); ++i) {
    h.enthalpy_J += core.enthalpy_J(i);
    h.enthalpy_magnitude_J += std::abs(core.enthalpy_J(i));
  }
  for (double m : core.moisture_kg()) h.water_kg += m;
  return h;
}

double relative(double a, double b, double scale) { return std::abs(a - b) / std::max(scale, 1e-300); }

}  // namespace

double Book::exchanged() const {
  CompensatedSum sum;
  for (const auto& t : terms) sum += t.value;
  return sum.value();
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

ThermalLedger::ThermalLedger(const ThermalCore& core) {
  const auto h = holdings(core);
  initial_enthalpy_J_ = h.enthalpy_J;
  initial_enthalpy_magnitude_J_ = h.enthalpy_magnitude_J;
  initial_water_kg_ = h.water_kg;
}

void ThermalLedger::add_window(const ThermalCore& core, double contact_heat_gross_J) {
  const auto& e = core.exchange();
  for (std::size_t i = 0; i < e.heat_from_gas_J.size(); ++i) {
    heat_from_gas_J_ += e.heat_from_gas_J[i];
    heat_from_gas_gross_J_ += std::abs(e.heat_from_gas_J[i]);
    external_heat_J_ += e.external_heat_J[i];
    external_heat_gross_J_ += std::abs(e.external_heat_J[i]);
  }
  for (std::size_t i = 0; i < e.vapour_released_kg.size(); ++i) {
    vapour_released_kg_ += e.vapour_released_kg[i];
    vapour_released_gross_kg_ += std::abs(e.vapour_released_kg[i]);
    vapour_enthalpy_J_ += e.vapour_enthalpy_J[i];
    vapour_enthalpy_gross_J_ += std::abs(e.vapour_enthalpy_J[i]);
  }
  contact_heat_gross_J_ += contact_heat_gross_J;
}

void ThermalLedger::record_removal(const ThermalCore& core, std::size_t i, double pending_heat_J) {
  const double left = core.enthalpy_J(i) + pending_heat_J;
  removed_enthalpy_J_ += left;
  removed_enthalpy_magnitude_J_ += std::abs(left);
  external_heat_J_ += pending_heat_J;
  external_heat_gross_J_ += std::abs(pending_heat_J);
  if (core.has_drying()) removed_water_kg_ += core.moisture_kg()[i];
}

void ThermalLedger::record_insertion(const ThermalCore& core, std::size_t i) {
  initial_enthalpy_J_ += core.enthalpy_J(i);
  initial_enthalpy_magnitude_J_ += std::abs(core.enthalpy_J(i));
  if (core.has_drying()) initial_water_kg_ += core.moisture_kg()[i];
}

template <class Ledger>
auto ThermalLedger::totals(Ledger& l) {
  return std::array{&l.initial_enthalpy_J_,      &l.initial_enthalpy_magnitude_J_, &l.initial_water_kg_,
                    &l.removed_enthalpy_J_,      &l.removed_enthalpy_magnitude_J_, &l.removed_water_kg_,
                    &l.heat_from_gas_J_,         &l.external_heat_J_,              &l.vapour_enthalpy_J_,
                    &l.vapour_released_kg_,      &l.heat_from_gas_gross_J_,        &l.external_heat_gross_J_,
                    &l.vapour_enthalpy_gross_J_, &l.vapour_released_gross_kg_,     &l.contact_heat_gross_J_};
}

std::vector<double> ThermalLedger::saved() const {
  std::vector<double> out;
  for (const CompensatedSum* t : totals(*this)) out.insert(out.end(), {t->value_part(), t->compensation()});
  return out;
}

void ThermalLedger::restore(std::span<const double> saved) {
  const auto t = totals(*this);
  for (std::size_t k = 0; k < t.size() && 2 * k + 1 < saved.size(); ++k) *t[k] = {saved[2 * k], saved[2 * k + 1]};
}

LedgerClosure ThermalLedger::close(const ThermalCore& core, std::optional<double> walls_gave_J) const {
  const auto now = holdings(core);
  LedgerClosure c;
  CompensatedSum energy_change = now.enthalpy_J, water_change = initial_water_kg_;
  energy_change += removed_enthalpy_J_;
  energy_change -= initial_enthalpy_J_;
  water_change -= now.water_kg;
  water_change -= removed_water_kg_;
  c.energy_change_J = energy_change.value();
  c.water_change_kg = water_change.value();
  c.water_evaporated_kg = vapour_released_kg_.value();
  c.held_enthalpy_J = now.enthalpy_J.value();
  c.held_water_kg = now.water_kg.value();
  Book energy{"particle energy", "J", "enthalpy change", c.energy_change_J,
              {{"heat from gas", heat_from_gas_J()}, {"contact and wall heat", external_heat_J()},
               {"vapour enthalpy", -vapour_enthalpy_J()}}};
  c.energy_exchanged_J = energy.exchanged();
  energy.scale = initial_enthalpy_magnitude_J_.value() + now.enthalpy_magnitude_J.value() +
                 removed_enthalpy_magnitude_J_.value() + heat_from_gas_gross_J_.value() +
                 external_heat_gross_J_.value() + vapour_enthalpy_gross_J_.value();
  Book water{"particle water", "kg", "water lost", c.water_change_kg, {{"vapour released", c.water_evaporated_kg}}};
  water.scale = initial_water_kg_.value() + now.water_kg.value() + removed_water_kg_.value() +
                vapour_released_gross_kg_.value();
  c.books = {energy, water};
  if (walls_gave_J) {
    Book walls{"wall heat", "J", "contact and wall heat the particles received", external_heat_J(),
               {{"heat the walls gave", *walls_gave_J}}};
    walls.scale = external_heat_gross_J_.value() + std::abs(*walls_gave_J) + contact_heat_gross_J_.value();
    c.books.push_back(walls);
  }
  return c;
}

double LedgerClosure::energy_relative_residual() const { return books[0].relative_residual(); }
double LedgerClosure::water_relative_residual() const { return books[1].relative_residual(); }
std::string LedgerClosure::verdict(double tolerance) const { return leaks(books, tolerance); }

}  // namespace kiln::particles
