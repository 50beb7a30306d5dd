#pragma once
// The books of the particles' energy and water: what they hold, what they exchanged in each window
// and what left with removed particles. close() compares the change of holdings with the sum of
// the exchanges; the residual is what leaked. With contact heat a third book compares the heat the
// particles received through contacts with what the walls gave (pair contacts cancel).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "thermal/thermal_core.hpp"

namespace kiln::particles {

/// One conservation check: a change of holdings against the sum of the signed flows that must make
/// it up, each named, with the scale its relative residual refers to.
struct Book {
  struct Term {
    std::string name;
    double value = 0;  // signed: what it adds to the change
  };
  std::string name;    // "particle energy"
  std::string unit;    // "J"
  std::string change_name;
  double change = 0;
  std::vector<Term> terms;
  double scale = 0;    // |change| + the magnitudes of every term (at least)

  [[nodiscard]] double exchanged() const;  // sum of the terms
  [[nodiscard]] double residual() const { return change - exchanged(); }
  [[nodiscard]] double relative_residual() const;
  /// "" when the book closes to `tolerance`, else one sentence naming every term and its value.
  [[nodiscard]] std::string leak(double tolerance) const;
};

/// The leak sentences of the books that do not close to `tolerance`, joined by "; " ("" when all close).
[[nodiscard]] std::string leaks(std::span<const Book> books, double tolerance);

struct LedgerClosure {
  double energy_change_J = 0;         // particle enthalpy now - at start (+ what left)
  double energy_exchanged_J = 0;      // heat from gas + external heat - vapour enthalpy
  double water_change_kg = 0;         // particle water at start - now (- what left)
  double water_evaporated_kg = 0;     // sum of the windows' vapour released
  std::vector<Book> books;            // energy, water and (given the walls' heat) wall heat
  [[nodiscard]] double energy_relative_residual() const;
  [[nodiscard]] double water_relative_residual() const;
  /// "" when every book closes to `tolerance`, else which book leaks, with each of its terms.
  [[nodiscard]] std::string verdict(double tolerance) const;
};

class ThermalLedger {
 public:
  explicit ThermalLedger(const ThermalCore& core);
  /// The window just computed; `contact_heat_gross_J`: the sum of |heat| through every contact in it
  /// (DemSystem::take_contact_heat_gross_J), the scale of the wall heat book.
  void add_window(const ThermalCore& core, double contact_heat_gross_J = 0.0);
  /// Books particle i before it is removed (outlets): its enthalpy and water leave the particles,
  /// with the contact heat it received in the window so far (DemSystem::pending_heat_J), which the
  /// thermal core never saw.
  void record_removal(const ThermalCore& core, std::size_t i, double pending_heat_J = 0.0);
  /// Books particle i just appended (inlets): its enthalpy and water join the particles' holdings.
  void record_insertion(const ThermalCore& core, std::size_t i);
  /// `walls_gave_J`: the heat all walls gave since the start (DemSystem::wall_heat_out_J summed),
  /// given when the particles have contact heat; it adds the wall heat book.
  [[nodiscard]] LedgerClosure close(const ThermalCore& core, std::optional<double> walls_gave_J = {}) const;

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
  double contact_heat_gross_J_ = 0;
};

}  // namespace kiln::particles
